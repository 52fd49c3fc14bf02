// Reading a script with yaml-cpp (used here and nowhere else): every node and value keeps the
// line and column it was written at, every problem is collected, none stops the reading.

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "rosto/core/error.hpp"
#include "rosto/core/file_io.hpp"
#include "rosto/core/text.hpp"
#include "rosto/dialogue/script.hpp"
#include "suggest.hpp"

namespace rosto::dialogue {

namespace {

class Reader {
  public:
    Reader(std::string file, std::vector<Diagnostic>& out) : file_(std::move(file)), out_(out) {}

    Position at(const YAML::Node& n) const {
        const YAML::Mark m = n.Mark();
        return {file_, m.line + 1, m.column + 1};
    }
    void error(const Position& where, const std::string& message) {
        out_.push_back({Diagnostic::Severity::Error, where, message});
    }
    void warning(const Position& where, const std::string& message) {
        out_.push_back({Diagnostic::Severity::Warning, where, message});
    }

    // The keys of map `n`, each checked against `allowed`; unknown ones are reported with the
    // nearest allowed key, repeated ones too.
    // `anyKey`: the keys are names of the author's (slots), not keywords.
    std::vector<std::pair<std::string, YAML::Node>> entries(const YAML::Node& n,
                                                            const std::vector<std::string>& allowed,
                                                            const std::string& what,
                                                            bool anyKey = false) {
        std::vector<std::pair<std::string, YAML::Node>> result;
        if (!n.IsMap()) {
            error(at(n), what + ": expected a mapping of 'key: value' lines");
            return result;
        }
        std::set<std::string> seen;
        for (auto it = n.begin(); it != n.end(); ++it) {
            const YAML::Node key = it->first;
            if (!key.IsScalar()) {
                error(at(key), what + ": a key must be a plain word");
                continue;
            }
            const std::string name = key.Scalar();
            if (!seen.insert(name).second) {
                error(at(key), what + ": '" + name + "' given twice");
                continue;
            }
            if (!anyKey && std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
                std::string best;
                size_t bestDistance = 3;
                for (const auto& candidate : allowed) {
                    const size_t d = editDistance(name, candidate);
                    if (d < bestDistance) {
                        bestDistance = d;
                        best = candidate;
                    }
                }
                std::string list;
                for (const auto& candidate : allowed) {
                    list += (list.empty() ? "" : ", ") + candidate;
                }
                error(at(key), "unknown key '" + name + "'" +
                                   (best.empty() ? "" : " — did you mean " + best + "?") + " (" +
                                   what + " takes " + list + ")");
                continue;
            }
            result.emplace_back(name, it->second);
        }
        return result;
    }

    std::optional<std::string> text(const YAML::Node& n, const std::string& what) {
        if (!n.IsScalar()) {
            error(at(n), what + ": expected text");
            return std::nullopt;
        }
        return n.Scalar();
    }

    std::optional<double> number(const YAML::Node& n, const std::string& what, double low,
                                 double high) {
        const auto t = n.IsScalar() ? std::optional(n.Scalar()) : std::nullopt;
        double v = 0;
        if (t) {
            try {
                size_t used = 0;
                v = std::stod(*t, &used);
                if (used != t->size() || !std::isfinite(v)) {
                    v = NAN;
                }
            } catch (const std::exception&) {
                v = NAN;
            }
        }
        if (!t || std::isnan(v) || v < low || v > high) {
            error(at(n), what + ": expected a number from " + trimmed(low) + " to " +
                             trimmed(high) + (t ? ", found '" + *t + "'" : ""));
            return std::nullopt;
        }
        return v;
    }

    std::optional<bool> boolean(const YAML::Node& n, const std::string& what) {
        if (n.IsScalar()) {
            const std::string& s = n.Scalar();
            if (s == "true" || s == "yes" || s == "sim") {
                return true;
            }
            if (s == "false" || s == "no" || s == "não" || s == "nao") {
                return false;
            }
        }
        error(at(n), what + ": expected true or false" +
                         (n.IsScalar() ? ", found '" + n.Scalar() + "'" : ""));
        return std::nullopt;
    }

    // A text or a list of texts (alternatives said in turn).
    Speech speech(const YAML::Node& n, const std::string& what) {
        Speech s;
        const auto add = [&](const YAML::Node& item) {
            if (const auto t = text(item, what)) {
                s.alternatives.push_back(*t);
                s.at.push_back(at(item));
            }
        };
        if (n.IsSequence()) {
            if (n.size() > kMaxAlternatives) {
                error(at(n), what + ": " + std::to_string(n.size()) + " sentences, more than " +
                                 std::to_string(kMaxAlternatives) + " said in turn");
                return s;
            }
            for (const auto& item : n) {
                add(item);
            }
            if (n.size() == 0) {
                error(at(n), what + ": an empty list; give at least one sentence");
            }
        } else {
            add(n);
        }
        return s;
    }

    // A node's or a slot's name reaches the operator's log and the screenshots' file names:
    // lower-case letters, digits and _ only.
    bool name(const YAML::Node& n, const std::string& value, const std::string& what) {
        const bool plain = !value.empty() && value.size() <= kMaxNameCharacters &&
                           std::all_of(value.begin(), value.end(), [](char c) {
                               return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
                           });
        if (!plain) {
            error(at(n), what + " " + core::text::echoed(value, kMaxNameCharacters) +
                             ": expected a name of 1 to " + std::to_string(kMaxNameCharacters) +
                             " lower-case letters a-z, digits and _");
        }
        return plain;
    }

    Timeouts timeouts(const YAML::Node& n, Timeouts t) {
        for (const auto& [key, value] :
             entries(n, {"reprompt_s", "more_time_s", "reset_s"}, "timeouts")) {
            if (const auto v = number(value, key, 3, 3600)) {
                (key == "reprompt_s"    ? t.repromptS
                 : key == "more_time_s" ? t.moreTimeS
                                        : t.resetS) = *v;
            }
        }
        return t;
    }

    const std::string& file() const { return file_; }

  private:
    static std::string trimmed(double v) {
        std::string s = std::to_string(v);
        s.erase(s.find_last_not_of('0') + 1);
        if (!s.empty() && s.back() == '.') {
            s.pop_back();
        }
        return s;
    }

    std::string file_;
    std::vector<Diagnostic>& out_;
};

std::optional<InputKind> inputKindNamed(const std::string& s) {
    static const std::map<std::string, InputKind> kinds = {
        {"digits", InputKind::Digits},  {"cpf", InputKind::Cpf},     {"date", InputKind::Date},
        {"day", InputKind::DayOfMonth}, {"yesno", InputKind::YesNo}, {"code", InputKind::Code}};
    const auto it = kinds.find(s);
    return it == kinds.end() ? std::nullopt : std::optional(it->second);
}

Ask readAsk(Reader& r, const YAML::Node& n) {
    Ask ask;
    ask.at = r.at(n);
    bool haveSlot = false;
    bool haveKind = false;
    for (const auto& [key, value] :
         r.entries(n, {"slot", "kind", "length", "min", "max", "secret", "confirm"}, "ask")) {
        if (key == "slot") {
            if (const auto t = r.text(value, "slot"); t && r.name(value, *t, "slot")) {
                ask.slot = *t;
                haveSlot = true;
            }
        } else if (key == "kind") {
            const auto t = r.text(value, "kind");
            const auto kind = t ? inputKindNamed(*t) : std::nullopt;
            if (t && !kind) {
                r.error(r.at(value),
                        "kind: expected digits, cpf, date, day, yesno or code, found '" + *t + "'");
            }
            if (kind) {
                ask.kind = *kind;
                haveKind = true;
            }
        } else if (key == "length") {
            if (const auto v = r.number(value, "length", 1, 32)) {
                ask.length = static_cast<int>(*v);
            }
        } else if (key == "min" || key == "max") {
            if (const auto v = r.number(value, key, 0, 1e15)) {
                (key == "min" ? ask.min : ask.max) = static_cast<long long>(*v);
            }
        } else if (key == "secret" || key == "confirm") {
            if (const auto v = r.boolean(value, key)) {
                (key == "secret" ? ask.secret : ask.confirm) = *v;
            }
        }
    }
    if (!haveSlot) {
        r.error(ask.at, "ask: needs a slot (the name the value is kept under)");
    }
    if (!haveKind) {
        r.error(ask.at, "ask: needs a kind (digits, cpf, date, day, yesno or code)");
    }
    if (ask.min && ask.max && *ask.min > *ask.max) {
        r.error(ask.at, "ask: min is larger than max");
    }
    if (ask.kind == InputKind::Code && ask.length == 0) {
        r.error(ask.at, "ask: a code needs its length (a booking code has 6)");
    }
    return ask;
}

Option readOption(Reader& r, const YAML::Node& n) {
    Option o;
    o.at = r.at(n);
    for (const auto& [key, value] : r.entries(n, {"key", "label", "next", "set"}, "option")) {
        if (key == "set") {
            for (const auto& [slot, v] : r.entries(value, {}, "set", true)) {
                if (const auto t = r.text(v, slot); t && r.name(v, slot, "set: slot")) {
                    o.set[slot] = *t;
                }
            }
            continue;
        }
        const auto t = r.text(value, key);
        if (!t) {
            continue;
        }
        if (key == "key") {
            o.key = *t;
            if (t->size() != 1 || (*t)[0] < '0' || (*t)[0] > '9') {
                r.error(r.at(value), "key: expected one keypad digit 0-9, found '" + *t + "'");
            }
        } else if (key == "label") {
            o.label = *t;
        } else {
            o.next = *t;
            o.nextAt = r.at(value);
        }
    }
    if (o.key.empty()) {
        r.error(o.at, "option: needs a key (the keypad digit)");
    }
    if (o.label.empty()) {
        r.error(o.at, "option: needs a label (the button text)");
    }
    if (o.next.empty()) {
        r.error(o.at, "option: needs next (the node it leads to)");
    }
    return o;
}

Node readNode(Reader& r, const YAML::Node& nameKey, const YAML::Node& n, const Timeouts& defaults) {
    Node node;
    node.name = nameKey.Scalar();
    node.at = r.at(nameKey);  // where its name is written
    const std::string& name = node.name;
    for (const auto& [key, value] :
         r.entries(n,
                   {"say", "options", "ask", "noinput", "nomatch", "next", "fail", "handoff", "end",
                    "barge_in", "timeouts"},
                   "node '" + name + "'")) {
        if (key == "say") {
            node.say = r.speech(value, "say");
        } else if (key == "noinput" || key == "nomatch") {
            (key == "noinput" ? node.noinput : node.nomatch) = r.speech(value, key);
        } else if (key == "options") {
            if (!value.IsSequence()) {
                r.error(r.at(value), "options: expected a list of { key, label, next }");
                continue;
            }
            for (const auto& item : value) {
                node.options.push_back(readOption(r, item));
            }
        } else if (key == "ask") {
            node.ask = readAsk(r, value);
        } else if (key == "next" || key == "fail") {
            if (const auto t = r.text(value, key)) {
                (key == "next" ? node.next : node.fail) = *t;
                (key == "next" ? node.nextAt : node.failAt) = r.at(value);
            }
        } else if (key == "handoff" || key == "end" || key == "barge_in") {
            if (const auto v = r.boolean(value, key)) {
                (key == "handoff" ? node.handoff : key == "end" ? node.end : node.bargeIn) = *v;
            }
        } else if (key == "timeouts") {
            node.timeouts = r.timeouts(value, defaults);
        }
    }
    return node;
}

// What `data:` or `presenter:` names must stay inside the script's own folder (a script copied
// to a terminal brings its files along; it never reaches elsewhere on the machine): a relative
// path without "..", that resolves (symbolic links followed) inside the folder, to something no
// other user may change. The path to use, or nothing with the problem reported.
std::optional<std::filesystem::path> insideFolder(Reader& r, const std::filesystem::path& folder,
                                                  const std::string& written, bool directory,
                                                  const std::string& what, const Position& where) {
    namespace fs = std::filesystem;
    const fs::path relative(written);
    const std::string quoted = "'" + written + "'";
    const auto refuse = [&](const std::string& why) {
        r.error(where, what + ": " + why);
        return std::nullopt;
    };
    if (relative.empty() || relative.is_absolute() ||
        std::any_of(relative.begin(), relative.end(),
                    [](const fs::path& p) { return p == ".."; })) {
        return refuse(quoted +
                      " must be a path inside the script's folder (no '/' at the start, no '..')");
    }
    std::error_code e;
    const fs::path base = fs::canonical(folder.empty() ? fs::path(".") : folder, e);
    const fs::path target = e ? fs::path() : fs::canonical(base / relative, e);
    if (e) {
        return refuse("cannot open " + std::string(directory ? "folder " : "file ") + quoted +
                      " (" + e.message() + ")");
    }
    const auto [end, _] = std::mismatch(base.begin(), base.end(), target.begin(), target.end());
    if (end != base.end()) {
        return refuse(quoted + " leads out of the script's folder (a symbolic link to " +
                      target.string() + ")");
    }
    const fs::file_status info = fs::status(target, e);
    if (e) {
        return refuse("cannot open " + quoted);
    }
    if (directory != fs::is_directory(info)) {
        return refuse(quoted + (directory ? " is not a folder" : " is not a file"));
    }
    if ((info.permissions() & (fs::perms::group_write | fs::perms::others_write)) !=
        fs::perms::none) {
        char mode[8];
        std::snprintf(mode, sizeof mode, "%04o",
                      static_cast<unsigned>(info.permissions() & fs::perms::mask));
        return refuse(quoted + " can be changed by other users (mode " + mode +
                      "); make it writable by its owner only (chmod go-w)");
    }
    return base / relative;
}

void readData(Reader& r, Script& script, const std::filesystem::path& folder,
              const Position& where) {
    const auto resolved = insideFolder(r, folder, script.dataFile, false, "data", where);
    if (!resolved) {
        return;
    }
    const std::filesystem::path path = *resolved;
    std::string bytes;
    try {
        bytes = core::readFile(path);
    } catch (const core::InputError& e) {
        r.error(where, "data: " + e.detail() + " (" + path.string() + ")");
        return;
    }
    std::vector<Diagnostic> problems;
    Reader data(path.string(), problems);
    try {
        const YAML::Node root = YAML::Load(bytes);
        if (!root.IsMap()) {
            data.error(data.at(root), "expected 'name: value' lines (demo values by name)");
        } else {
            for (auto it = root.begin(); it != root.end(); ++it) {
                if (!it->first.IsScalar() || !it->second.IsScalar()) {
                    data.error(data.at(it->first), "expected 'name: value' with a plain value");
                    continue;
                }
                script.data[it->first.Scalar()] = it->second.Scalar();
                script.dataAt[it->first.Scalar()] = data.at(it->first);
            }
        }
    } catch (const YAML::Exception& e) {
        data.error({path.string(), e.mark.line + 1, e.mark.column + 1}, e.msg);
    }
    for (auto& d : problems) {
        r.error(d.at, d.message);
    }
}

// Where the first alias (*name) is used, if any: found from the parser's events before the
// document is built.
std::optional<YAML::Mark> firstAlias(const std::string& text) {
    class Finder : public YAML::EventHandler {
      public:
        std::optional<YAML::Mark> alias;
        void OnDocumentStart(const YAML::Mark&) override {}
        void OnDocumentEnd() override {}
        void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
        void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
            if (!alias) {
                alias = mark;
            }
        }
        void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                      const std::string&) override {}
        void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                             YAML::EmitterStyle::value) override {}
        void OnSequenceEnd() override {}
        void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                        YAML::EmitterStyle::value) override {}
        void OnMapEnd() override {}
    };
    std::istringstream in(text);
    Finder finder;
    try {
        YAML::Parser parser(in);
        while (!finder.alias && parser.HandleNextDocument(finder)) {
        }
    } catch (const YAML::Exception&) {
        // the syntax error is reported when the document is built
    }
    return finder.alias;
}

}  // namespace

const Node* Script::find(const std::string& name) const {
    for (const auto& n : nodes) {
        if (n.name == name) {
            return &n;
        }
    }
    return nullptr;
}

std::string Diagnostic::format() const {
    std::string s = at.file;
    if (at.line > 0) {
        s.append(":").append(std::to_string(at.line));
        if (at.column > 0) {
            s.append(":").append(std::to_string(at.column));
        }
    }
    return s.append(severity == Severity::Error ? ": error: " : ": warning: ").append(message);
}

LoadResult parseScript(const std::string& text, const std::string& file,
                       const std::filesystem::path& folder) {
    LoadResult result;
    Reader r(file, result.diagnostics);
    Script script;
    script.file = file;
    if (text.size() > kMaxScriptBytes) {
        r.error({file, 1, 1}, "the script has " + std::to_string(text.size()) +
                                  " bytes, more than " + std::to_string(kMaxScriptBytes) +
                                  " (a script of 200 nodes has about 30 000)");
        return result;
    }
    if (const auto alias = firstAlias(text)) {
        r.error({file, alias->line + 1, alias->column + 1},
                "YAML aliases (*name) are not accepted in a script: write the text out where it "
                "is used (an alias repeats what it names, as often as it is used)");
        return result;
    }
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
        r.error({file, e.mark.line + 1, e.mark.column + 1}, "YAML syntax: " + e.msg);
        return result;
    }
    bool haveNodes = false;
    Position dataAt;
    Position presenterAt;
    // timeouts first: the nodes' overrides start from the script's values
    if (root.IsMap() && root["timeouts"]) {
        script.timeouts = r.timeouts(root["timeouts"], script.timeouts);
    }
    for (const auto& [key, value] :
         r.entries(root, {"service", "presenter", "voice", "timeouts", "data", "start", "nodes"},
                   "the script")) {
        if (key == "service" || key == "presenter" || key == "data" || key == "start") {
            const auto t = r.text(value, key);
            if (!t) {
                continue;
            }
            if (key == "service") {
                script.service = *t;
            } else if (key == "presenter") {
                script.presenter = *t;
                presenterAt = r.at(value);
            } else if (key == "data") {
                script.dataFile = *t;
                dataAt = r.at(value);
            } else {
                script.start = *t;
                script.startAt = r.at(value);
            }
        } else if (key == "voice") {
            for (const auto& [vkey, vvalue] : r.entries(value, {"rate"}, "voice")) {
                if (const auto v = r.number(vvalue, vkey, 0.5, 2.0)) {
                    script.voiceRate = *v;
                }
            }
        } else if (key == "nodes") {
            haveNodes = true;
            if (!value.IsMap()) {
                r.error(r.at(value), "nodes: expected the nodes by name");
                continue;
            }
            if (value.size() > kMaxNodes) {
                r.error(r.at(value), "nodes: " + std::to_string(value.size()) +
                                         " nodes, more than " + std::to_string(kMaxNodes));
                return result;
            }
            std::set<std::string> names;
            for (auto it = value.begin(); it != value.end(); ++it) {
                if (!it->first.IsScalar()) {
                    r.error(r.at(it->first), "nodes: a node's name must be a plain word");
                    continue;
                }
                const std::string name = it->first.Scalar();
                if (!r.name(it->first, name, "node name")) {
                    continue;
                }
                if (!names.insert(name).second) {
                    r.error(r.at(it->first), "node '" + name + "' defined twice");
                    continue;
                }
                script.nodes.push_back(readNode(r, it->first, it->second, script.timeouts));
            }
        }
    }
    if (root.IsMap()) {
        if (!haveNodes) {
            r.error({file, 1, 1}, "the script has no nodes");
        }
        if (script.start.empty()) {
            r.error({file, 1, 1}, "the script needs 'start: NODE' (where a dialogue begins)");
        }
        if (!script.dataFile.empty()) {
            readData(r, script, folder, dataAt);
        }
        if (script.presenter != "default") {
            if (const auto dir =
                    insideFolder(r, folder, script.presenter, true, "presenter", presenterAt)) {
                script.presenter = dir->string();
            }
        }
    }
    for (auto& d : validate(script)) {
        result.diagnostics.push_back(std::move(d));
    }
    std::stable_sort(result.diagnostics.begin(), result.diagnostics.end(),
                     [](const Diagnostic& a, const Diagnostic& b) {
                         return std::tie(a.at.file, a.at.line, a.at.column) <
                                std::tie(b.at.file, b.at.line, b.at.column);
                     });
    const bool errors =
        std::any_of(result.diagnostics.begin(), result.diagnostics.end(),
                    [](const Diagnostic& d) { return d.severity == Diagnostic::Severity::Error; });
    if (!errors) {
        result.script = std::move(script);
    }
    return result;
}

LoadResult loadScript(const std::filesystem::path& file) {
    std::string text;
    try {
        text = core::readFile(file, kMaxScriptBytes);
    } catch (const core::InputError& e) {
        // Built member by member: GCC 12 at -O3 warns (maybe-uninitialized, a false positive)
        // on the brace-initialised temporary.
        Diagnostic unreadable;
        unreadable.at.file = file.string();
        unreadable.message = e.detail();
        LoadResult result;
        result.diagnostics.push_back(std::move(unreadable));
        return result;
    }
    return parseScript(text, file.string(), file.parent_path());
}

}  // namespace rosto::dialogue
