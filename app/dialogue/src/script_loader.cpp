// Reading a script with yaml-cpp (used here and nowhere else): every node and value keeps the
// line and column it was written at, every problem is collected, none stops the reading.

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

#include "rosto/core/error.hpp"
#include "rosto/core/file_io.hpp"
#include "rosto/core/image_header.hpp"
#include "rosto/core/text.hpp"
#include "rosto/core/utf8.hpp"
#include "rosto/dialogue/script.hpp"
#include "script_reader.hpp"
#include "suggest.hpp"

namespace rosto::dialogue {

namespace {

using yaml::Reader;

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
    if (directory ? !fs::is_directory(info) : !fs::is_regular_file(info)) {
        // a FIFO or a device is no file: opening one can wait for ever or never end
        return refuse(quoted + (directory ? " is not a folder" : " is not a file"));
    }
    struct ::stat owner {};
    if (::stat(target.c_str(), &owner) == 0 && owner.st_uid != ::geteuid() && owner.st_uid != 0) {
        return refuse(quoted + " belongs to another user (uid " + std::to_string(owner.st_uid) +
                      "); it must be this user's or root's");
    }
    // the folders it is in, up to the script's: a folder others may write lets them swap the file
    for (fs::path up = target.parent_path(); up.string().size() >= base.string().size();
         up = up.parent_path()) {
        const auto folderPerms = fs::status(up, e).permissions();
        if (!e &&
            (folderPerms & (fs::perms::group_write | fs::perms::others_write)) != fs::perms::none) {
            char mode[8];
            std::snprintf(mode, sizeof mode, "%04o",
                          static_cast<unsigned>(folderPerms & fs::perms::mask));
            return refuse(quoted + " is in a folder other users can write to (" + up.string() +
                          ", mode " + mode + "); make it writable by its owner only (chmod go-w)");
        }
        if (up == base || !up.has_parent_path() || up == up.parent_path()) {
            break;
        }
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
                if (it->first.IsScalar() && it->first.Scalar() == "services") {
                    yaml::readServices(data, it->second, script);
                    continue;
                }
                if (!it->first.IsScalar() || !it->second.IsScalar()) {
                    data.error(data.at(it->first),
                               "expected 'name: value' with a plain value (or services: the "
                               "host's answers by service)");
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
        // One document, as YAML::Load reads: asked for more, yaml-cpp 0.7 can go round for ever
        // on a malformed stream (the script fuzzer found a 587-byte one).
        YAML::Parser parser(in);
        parser.HandleNextDocument(finder);
    } catch (const YAML::Exception&) {
        // the syntax error is reported when the document is built
    }
    return finder.alias;
}

// The nodes by name; false when there are more than anyone would write (reading stops).
bool readNodes(Reader& r, const YAML::Node& value, Script& script) {
    if (!value.IsMap()) {
        r.error(r.at(value), "nodes: expected the nodes by name");
        return true;
    }
    if (value.size() > kMaxNodes) {
        r.error(r.at(value), "nodes: " + std::to_string(value.size()) + " nodes, more than " +
                                 std::to_string(kMaxNodes));
        return false;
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
        script.nodes.push_back(yaml::readNode(r, it->first, it->second, script.timeouts));
    }
    return true;
}

// A YAML syntax error in an author's words, where the mistake most likely began: yaml-cpp
// reports where it noticed ("end of map not found" for a quote left open two lines above).
Diagnostic syntaxError(const std::string& text, const std::string& file, const YAML::Mark& mark,
                       const std::string& said) {
    static const std::map<std::string, std::string> kPlain = {
        {"end of map not found", "a mapping ends where it cannot"},
        {"end of map flow not found", "a '{' is not closed by its '}'"},
        {"end of sequence flow not found", "a '[' is not closed by its ']'"},
        {"end of sequence not found", "a list ends where it cannot"},
        {"illegal map value", "a ': ' inside a value (put the text in quotes)"},
        {"end of quoted scalar not found", "a quote is not closed"},
    };
    const auto plain = kPlain.find(said);
    std::string message = "YAML syntax: " + (plain != kPlain.end() ? plain->second : said);
    Diagnostic d;
    d.at = {file, mark.line + 1, mark.column + 1};
    // the last line up to the error with a double quote left open
    std::istringstream lines(text);
    std::string line;
    for (int n = 0; n <= mark.line && std::getline(lines, line); ++n) {
        size_t open = std::string::npos;
        for (size_t i = 0; i < line.size(); ++i) {
            if (line[i] == '#' && open == std::string::npos && (i == 0 || line[i - 1] == ' ')) {
                break;  // a comment
            }
            if (line[i] == '"' && (i == 0 || line[i - 1] != '\\')) {
                open = open == std::string::npos ? i : std::string::npos;
            }
        }
        if (open != std::string::npos) {
            d.at = {file, n + 1, static_cast<int>(open) + 1};
            message =
                "YAML syntax: the quote opened here is not closed on its line (yaml-cpp "
                "noticed at " +
                std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1) + ": " +
                said + ")";
        }
    }
    d.message = message;
    return d;
}

// The script's YAML, refused (with the reason reported) when it is too large, uses aliases or
// is not YAML.
std::optional<YAML::Node> loadYaml(const std::string& text, const std::string& file, Reader& r) {
    if (text.size() > kMaxScriptBytes) {
        r.error({file, 1, 1}, "the script has " + std::to_string(text.size()) +
                                  " bytes, more than " + std::to_string(kMaxScriptBytes) +
                                  " (a script of 200 nodes has about 30 000)");
        return std::nullopt;
    }
    if (const auto alias = firstAlias(text)) {
        r.error({file, alias->line + 1, alias->column + 1},
                "YAML aliases (*name) are not accepted in a script: write the text out where it "
                "is used (an alias repeats what it names, as often as it is used)");
        return std::nullopt;
    }
    try {
        return YAML::Load(text);
    } catch (const YAML::Exception& e) {
        const Diagnostic d = syntaxError(text, file, e.mark, e.msg);
        r.error(d.at, d.message);
        return std::nullopt;
    }
}

// The diagnostics in the order of the script's lines; the script only when none is an error.
void finish(Script& script, LoadResult& result) {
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
    if (result.diagnostics.size() > kMaxDiagnostics) {
        // as compilers do: a file of thousands of mistakes is one mistake repeated
        const size_t more = result.diagnostics.size() - kMaxDiagnostics;
        result.diagnostics.resize(kMaxDiagnostics);
        result.diagnostics.push_back(
            {errors ? Diagnostic::Severity::Error : Diagnostic::Severity::Warning,
             result.diagnostics.back().at,
             "and " + std::to_string(more) + " more problems (the first " +
                 std::to_string(kMaxDiagnostics) + " are shown)"});
    }
    if (!errors) {
        result.script = std::move(script);
    }
}

// Why a logo cannot be drawn ("" when it can), from the PNG's header: its size is bounded
// before anything is decoded.
std::string logoProblem(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::string header(core::kPngHeaderBytes, '\0');
    in.read(header.data(), static_cast<std::streamsize>(header.size()));
    header.resize(static_cast<size_t>(in.gcount()));
    if (!core::isPng(header)) {
        return "is not a PNG file";
    }
    const auto [width, height] = core::declaredImageSize(header);
    if (width > kMaxLogoPixels || height > kMaxLogoPixels) {
        return "is " + std::to_string(width) + "×" + std::to_string(height) +
               " pixels; a logo is at most " + std::to_string(kMaxLogoPixels) + "×" +
               std::to_string(kMaxLogoPixels) + " (it is drawn a few hundred pixels high)";
    }
    return {};
}

// look: { logo: FILE, primary: "#RRGGBB", accent: …, background: … }
void readLook(Reader& r, const YAML::Node& n, const std::filesystem::path& folder, Look& look) {
    for (const auto& [key, value] :
         r.entries(n, {"logo", "primary", "accent", "background"}, "look")) {
        const auto t = r.text(value, "look." + key);
        if (!t) {
            continue;
        }
        if (key == "logo") {
            look.logoAt = r.at(value);
            if (std::filesystem::path(*t).extension() != ".png") {
                r.error(look.logoAt, "look.logo: " + core::text::echoed(*t) +
                                         " is not a PNG (render an SVG to PNG first, e.g. "
                                         "rsvg-convert -h 96 logo.svg -o logo.png)");
            } else if (const auto file =
                           insideFolder(r, folder, *t, false, "look.logo", look.logoAt)) {
                if (const std::string problem = logoProblem(*file); !problem.empty()) {
                    r.error(look.logoAt, "look.logo: " + core::text::echoed(*t) + " " + problem);
                } else {
                    look.logo = file->string();
                }
            }
            continue;
        }
        const auto colour = core::parseHexColour(*t);
        if (!colour) {
            r.error(r.at(value), "look." + key + ": expected a colour as #RRGGBB, found " +
                                     core::text::echoed(*t));
            continue;
        }
        std::optional<core::Rgb>& field = key == "primary"  ? look.primary
                                          : key == "accent" ? look.accent
                                                            : look.background;
        Position& at = key == "primary"  ? look.primaryAt
                       : key == "accent" ? look.accentAt
                                         : look.backgroundAt;
        field = *colour;
        at = r.at(value);
    }
}

}  // namespace

Position Speech::placeOf(size_t i, size_t offset) const {
    if (i >= lines.size() || lines[i].empty()) {
        return i < at.size() ? at[i] : Position{};
    }
    const auto& starts = lines[i];
    size_t line = 0;
    while (line + 1 < starts.size() && starts[line + 1].first <= offset) {
        ++line;
    }
    Position p = starts[line].second;
    // columns count characters, as an editor shows them, not the bytes of "é"
    const std::string& text = alternatives[i];
    const size_t from = starts[line].first;
    const size_t to = std::min(offset, text.size());
    if (from < to) {
        p.column += static_cast<int>(
            core::utf8::countCodePoints(std::string_view(text).substr(from, to - from)));
    }
    return p;
}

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
    Reader r(file, result.diagnostics, &text);
    Script script;
    script.file = file;
    const std::optional<YAML::Node> loaded = loadYaml(text, file, r);
    if (!loaded) {
        return result;
    }
    const YAML::Node& root = *loaded;
    bool haveNodes = false;
    Position dataAt;
    Position presenterAt;
    // timeouts first: the nodes' overrides start from the script's values
    if (root.IsMap() && root["timeouts"]) {
        script.timeouts = r.timeouts(root["timeouts"], script.timeouts);
    }
    for (const auto& [key, value] : r.entries(root,
                                              {"service", "presenter", "look", "voice", "timeouts",
                                               "data", "lists", "start", "nodes"},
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
        } else if (key == "look") {
            readLook(r, value, folder, script.look);
        } else if (key == "lists") {
            yaml::readLists(r, value, script);
        } else if (key == "voice") {
            for (const auto& [vkey, vvalue] : r.entries(value, {"rate"}, "voice")) {
                if (const auto v = r.number(vvalue, vkey, 0.5, 2.0)) {
                    script.voiceRate = *v;
                }
            }
        } else if (key == "nodes") {
            haveNodes = true;
            if (!readNodes(r, value, script)) {
                return result;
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
    finish(script, result);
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
