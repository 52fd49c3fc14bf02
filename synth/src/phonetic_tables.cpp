#include "rosto/synth/phonetic_tables.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "rosto/core/error.hpp"
#include "rosto/core/file_io.hpp"
#include "rosto/core/text.hpp"
#include "rosto/synth/phone_symbol.hpp"

namespace rosto::synth {

char contextClassLetter(ContextClass c) {
    switch (c) {
        case ContextClass::Pause:
            return '#';
        case ContextClass::I:
            return 'I';
        case ContextClass::A:
            return 'A';
        case ContextClass::U:
            return 'U';
    }
    return '?';
}

namespace {

constexpr int kFormatVersion = 1;

struct Statement {
    int line;
    std::vector<std::string> fields;
};

struct Section {
    std::string name;
    int line = 0;
    std::vector<Statement> statements;
};

std::string join(const std::vector<std::string>& items, std::string_view sep) {
    std::string out;
    for (size_t i = 0; i < items.size(); ++i) {
        if (i > 0) {
            out += sep;
        }
        out += items[i];
    }
    return out;
}

std::optional<ContextClass> parseContextLetter(std::string_view s) {
    if (s == "#")
        return ContextClass::Pause;
    if (s == "I")
        return ContextClass::I;
    if (s == "A")
        return ContextClass::A;
    if (s == "U")
        return ContextClass::U;
    return std::nullopt;
}

int rightColumn(ContextClass c) {
    return static_cast<int>(c) - 1;
}

}  // namespace

// Builds PhoneticTables section by section in dependency order, so sections may appear in any
// order in the file.
class TablesParser {
  public:
    TablesParser(std::string source) : source_(std::move(source)) {}

    PhoneticTables parse(std::string_view content) {
        split(content);
        parseVisemes();
        parseGroups();
        parseAliases();
        parseContextClasses();
        parseExtremes();
        parseVowelVisemes();
        parseVowelContexts();
        parseSyllables();
        parseGrids();
        parseLipReading();
        checkEveryVisemeUsed();
        return std::move(t_);
    }

  private:
    [[noreturn]] void fail(int line, const std::string& message) const {
        throw core::InputError(source_, line, message);
    }

    void split(std::string_view content) {
        bool sawFormat = false;
        Section* current = nullptr;
        for (const auto& line : core::text::splitLines(content)) {
            std::string_view body = line.text;
            if (const auto semicolon = body.find(';'); semicolon != std::string_view::npos) {
                body = body.substr(0, semicolon);
            }
            body = core::text::trim(body);
            if (body.empty()) {
                continue;
            }
            if (body.front() == '[') {
                if (body.back() != ']') {
                    fail(line.number, "section header must be written [name]");
                }
                if (!sawFormat) {
                    fail(line.number, "expected 'format " + std::to_string(kFormatVersion) +
                                          "' before the first section");
                }
                std::string name(core::text::trim(body.substr(1, body.size() - 2)));
                for (const auto& s : sections_) {
                    if (s.name == name) {
                        fail(line.number, "section [" + name + "] appears twice (first at line " +
                                              std::to_string(s.line) + ")");
                    }
                }
                sections_.push_back({name, line.number, {}});
                current = &sections_.back();
                continue;
            }
            Statement st{line.number, {}};
            for (const auto f : core::text::splitFields(body)) {
                st.fields.emplace_back(f);
            }
            if (current == nullptr) {
                if (st.fields.size() == 2 && st.fields[0] == "format") {
                    if (st.fields[1] != std::to_string(kFormatVersion)) {
                        fail(line.number, "unsupported format version '" + st.fields[1] +
                                              "' (this program reads format " +
                                              std::to_string(kFormatVersion) + ")");
                    }
                    sawFormat = true;
                    continue;
                }
                fail(line.number, "expected 'format " + std::to_string(kFormatVersion) +
                                      "' or a [section] header");
            }
            current->statements.push_back(std::move(st));
        }
        if (!sawFormat) {
            fail(0, "not a phonetic tables file: 'format " + std::to_string(kFormatVersion) +
                        "' is missing");
        }
        static const std::set<std::string> kKnown = {
            "visemes",  "groups",          "aliases",   "vowel-visemes", "vowel-contexts",
            "extremes", "context-classes", "syllables", "lip-reading"};
        for (const auto& s : sections_) {
            if (!kKnown.count(s.name) && s.name.rfind("grid ", 0) != 0) {
                fail(s.line, "unknown section [" + s.name + "]; expected one of [" +
                                 join({kKnown.begin(), kKnown.end()}, "], [") + "], [grid G]");
            }
        }
    }

    const Section& require(const std::string& name) const {
        for (const auto& s : sections_) {
            if (s.name == name) {
                return s;
            }
        }
        fail(0, "section [" + name + "] is missing");
    }

    void expectFields(const Statement& st, size_t count, const std::string& what) const {
        if (st.fields.size() != count) {
            fail(st.line, "expected " + what + " (" + std::to_string(count) + " fields), found " +
                              std::to_string(st.fields.size()));
        }
    }

    VisemeId visemeNamed(const Statement& st, const std::string& name, VisemeClass wanted,
                         const std::string& role) const {
        const auto id = t_.findViseme(name);
        if (!id) {
            fail(st.line, "unknown viseme '" + name + "' (" + role + ")");
        }
        if (t_.visemes_[*id].visemeClass != wanted) {
            fail(st.line, "viseme '" + name + "' is not a " +
                              (wanted == VisemeClass::Vowel ? "vowel" : "consonant") + " viseme (" +
                              role + ")");
        }
        used_.insert(*id);
        return *id;
    }

    GroupId groupNamed(const Statement& st, const std::string& name,
                       std::optional<SegmentKind> wanted, const std::string& role) const {
        const auto id = t_.findGroup(normalizePhoneSymbol(name));
        if (!id) {
            fail(st.line, "unknown group '" + name + "' (" + role +
                              "); groups are named by their representative phone");
        }
        if (wanted && t_.groups_[*id].kind != *wanted) {
            fail(st.line, "group '" + name + "' is not a " +
                              (*wanted == SegmentKind::Vowel ? "vowel" : "consonant") + " group (" +
                              role + ")");
        }
        return *id;
    }

    void parseVisemes() {
        const auto& section = require("visemes");
        std::map<int, int> lineOfIndex;
        for (const auto& st : section.statements) {
            expectFields(st, 3, "'INDEX NAME CLASS'");
            int index = 0;
            const auto& f = st.fields[0];
            const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), index);
            if (ec != std::errc() || ptr != f.data() + f.size() || index < 1) {
                fail(st.line, "viseme index must be a whole number from 1, found '" + f + "'");
            }
            if (lineOfIndex.count(index)) {
                fail(st.line, "viseme index " + f + " already used at line " +
                                  std::to_string(lineOfIndex[index]));
            }
            lineOfIndex[index] = st.line;
            if (t_.findViseme(st.fields[1])) {
                fail(st.line, "viseme name '" + st.fields[1] + "' defined twice");
            }
            Viseme v;
            v.index = index;
            v.name = st.fields[1];
            const auto& cls = st.fields[2];
            if (cls == "rest") {
                v.visemeClass = VisemeClass::Rest;
            } else if (cls == "consonant") {
                v.visemeClass = VisemeClass::Consonant;
            } else if (cls == "vowel") {
                v.visemeClass = VisemeClass::Vowel;
            } else {
                fail(st.line, "viseme class must be rest, consonant or vowel, found '" + cls + "'");
            }
            if (v.visemeClass == VisemeClass::Rest) {
                if (t_.restViseme_ >= 0) {
                    fail(st.line, "a second rest viseme; exactly one is allowed");
                }
                t_.restViseme_ = static_cast<VisemeId>(t_.visemes_.size());
                used_.insert(t_.restViseme_);
            }
            t_.visemes_.push_back(std::move(v));
        }
        if (t_.visemes_.empty()) {
            fail(section.line, "[visemes] is empty");
        }
        if (t_.restViseme_ < 0) {
            fail(section.line, "no rest viseme in [visemes]");
        }
        int expected = 1;
        for (const auto& [index, line] : lineOfIndex) {
            if (index != expected) {
                fail(line, "viseme indices must run 1.." + std::to_string(lineOfIndex.size()) +
                               " without gaps; " + std::to_string(expected) + " is missing");
            }
            ++expected;
        }
    }

    void parseGroups() {
        const auto& section = require("groups");
        std::map<std::string, int> lineOfPhone;
        for (const auto& st : section.statements) {
            if (st.fields.size() < 3) {
                fail(st.line, "expected 'REPRESENTATIVE CLASS MEMBER...'");
            }
            HomophemeGroup g;
            g.representative = normalizePhoneSymbol(st.fields[0]);
            if (t_.findGroup(g.representative)) {
                fail(st.line, "group '" + st.fields[0] + "' defined twice");
            }
            const auto& cls = st.fields[1];
            if (cls == "consonant") {
                g.kind = SegmentKind::Consonant;
            } else if (cls == "vowel") {
                g.kind = SegmentKind::Vowel;
            } else if (cls == "silence") {
                g.kind = SegmentKind::Silence;
            } else {
                fail(st.line,
                     "group class must be consonant, vowel or silence, found '" + cls + "'");
            }
            const auto groupId = static_cast<GroupId>(t_.groups_.size());
            bool hasRepresentative = false;
            for (size_t i = 2; i < st.fields.size(); ++i) {
                const std::string symbol = normalizePhoneSymbol(st.fields[i]);
                if (symbol.empty()) {
                    fail(st.line, "empty phone symbol '" + st.fields[i] + "'");
                }
                if (lineOfPhone.count(symbol)) {
                    fail(st.line, "phone '" + st.fields[i] + "' is already in a group at line " +
                                      std::to_string(lineOfPhone[symbol]));
                }
                lineOfPhone[symbol] = st.line;
                hasRepresentative = hasRepresentative || symbol == g.representative;
                g.members.push_back(static_cast<PhoneId>(t_.phones_.size()));
                t_.phones_.push_back({symbol, groupId});
            }
            if (!hasRepresentative) {
                fail(st.line,
                     "the representative '" + st.fields[0] + "' must be one of the members");
            }
            if (g.kind == SegmentKind::Silence) {
                if (t_.silenceGroup_ >= 0) {
                    fail(st.line, "a second silence group; exactly one is allowed");
                }
                t_.silenceGroup_ = groupId;
            }
            t_.groups_.push_back(std::move(g));
        }
        if (t_.silenceGroup_ < 0) {
            fail(section.line, "no silence group (e.g. '#  silence  #') in [groups]");
        }
        t_.codaPhone_.assign(t_.phones_.size(), false);
        t_.onsetObstruent_.assign(t_.phones_.size(), false);
        t_.onsetLiquid_.assign(t_.phones_.size(), false);
    }

    void parseAliases() {
        for (const auto& st : optionalSection("aliases")) {
            expectFields(st, 2, "'ALIAS PHONE'");
            const std::string alias = normalizePhoneSymbol(st.fields[0]);
            if (t_.findPhone(alias)) {
                fail(st.line, "alias '" + st.fields[0] + "' is already a phone or alias");
            }
            const auto target = t_.findPhone(st.fields[1]);
            if (!target) {
                fail(st.line, "alias target '" + st.fields[1] + "' is not a phone of [groups]");
            }
            t_.aliases_.emplace_back(alias, *target);
        }
    }

    void parseContextClasses() {
        const auto& section = require("context-classes");
        for (const auto& st : section.statements) {
            expectFields(st, 2, "'EXTREME-VOWEL CLASS'");
            const GroupId g = groupNamed(st, st.fields[0], SegmentKind::Vowel, "extreme vowel");
            const auto cls = parseContextLetter(st.fields[1]);
            if (!cls || *cls == ContextClass::Pause) {
                fail(st.line, "context class must be I, A or U, found '" + st.fields[1] + "'");
            }
            if (extremeClass_.count(g)) {
                fail(st.line, "extreme vowel '" + st.fields[0] + "' listed twice");
            }
            extremeClass_[g] = *cls;
        }
    }

    void parseExtremes() {
        const auto& section = require("extremes");
        std::set<GroupId> seen;
        for (const auto& st : section.statements) {
            expectFields(st, 2, "'VOWEL-GROUP EXTREME-VOWEL'");
            const GroupId g = groupNamed(st, st.fields[0], SegmentKind::Vowel, "vowel group");
            const GroupId e = groupNamed(st, st.fields[1], SegmentKind::Vowel, "extreme vowel");
            if (!seen.insert(g).second) {
                fail(st.line, "vowel group '" + st.fields[0] + "' listed twice");
            }
            const auto cls = extremeClass_.find(e);
            if (cls == extremeClass_.end()) {
                fail(st.line,
                     "extreme vowel '" + st.fields[1] + "' has no row in [context-classes]");
            }
            t_.groups_[g].contextClass = cls->second;
        }
        requireEveryVowelGroup(seen, section, "[extremes]");
    }

    void parseVowelVisemes() {
        const auto& section = require("vowel-visemes");
        std::set<GroupId> seen;
        for (const auto& st : section.statements) {
            expectFields(st, 2, "'VOWEL-GROUP VISEME'");
            const GroupId g = groupNamed(st, st.fields[0], SegmentKind::Vowel, "vowel group");
            if (!seen.insert(g).second) {
                fail(st.line, "vowel group '" + st.fields[0] + "' listed twice");
            }
            t_.groups_[g].defaultViseme =
                visemeNamed(st, st.fields[1], VisemeClass::Vowel, "vowel viseme");
        }
        requireEveryVowelGroup(seen, section, "[vowel-visemes]");
    }

    void parseVowelContexts() {
        for (const auto& st : optionalSection("vowel-contexts")) {
            expectFields(st, 4, "'VOWEL-GROUP VISEME LEFT-GROUP RIGHT-GROUP'");
            VowelContextRule rule{};
            rule.vowel = groupNamed(st, st.fields[0], SegmentKind::Vowel, "vowel group");
            rule.viseme = visemeNamed(st, st.fields[1], VisemeClass::Vowel, "vowel viseme");
            rule.left = groupNamed(st, st.fields[2], std::nullopt, "left neighbour");
            rule.right = groupNamed(st, st.fields[3], std::nullopt, "right neighbour");
            t_.vowelRules_.push_back(rule);
        }
    }

    void parseSyllables() {
        const auto& section = require("syllables");
        std::set<std::string> seen;
        for (const auto& st : section.statements) {
            const std::string& key = st.fields[0];
            if (!seen.insert(key).second) {
                fail(st.line, "'" + key + "' given twice");
            }
            if (key == "onset-obstruents" || key == "onset-liquids" || key == "coda-phones") {
                if (st.fields.size() < 2) {
                    fail(st.line, "expected '" + key + " PHONE...'");
                }
                auto& flags = key == "coda-phones"        ? t_.codaPhone_
                              : key == "onset-obstruents" ? t_.onsetObstruent_
                                                          : t_.onsetLiquid_;
                for (size_t i = 1; i < st.fields.size(); ++i) {
                    const auto p = t_.findPhone(st.fields[i]);
                    if (!p || t_.groupOf(*p).kind != SegmentKind::Consonant) {
                        fail(st.line,
                             key + ": '" + st.fields[i] + "' is not a consonant of [groups]");
                    }
                    flags[*p] = true;
                }
            } else if (key == "epenthetic-vowel") {
                expectFields(st, 2, "'epenthetic-vowel VOWEL-GROUP'");
                const GroupId g = groupNamed(st, st.fields[1], SegmentKind::Vowel, key);
                t_.epentheticContext_ = t_.groups_[g].contextClass;
            } else if (key == "lone-consonant") {
                expectFields(
                    st, 3, "'lone-consonant LEFT RIGHT' (LEFT one of # I A U, RIGHT one of I A U)");
                const auto left = parseContextLetter(st.fields[1]);
                const auto right = parseContextLetter(st.fields[2]);
                if (!left || !right || *right == ContextClass::Pause) {
                    fail(st.line, "expected LEFT in # I A U and RIGHT in I A U");
                }
                t_.loneContext_ = {*left, *right};
            } else {
                fail(st.line, "unknown key '" + key +
                                  "'; expected onset-obstruents, onset-liquids, coda-phones, "
                                  "epenthetic-vowel or lone-consonant");
            }
        }
        for (const char* key : {"onset-obstruents", "onset-liquids", "coda-phones",
                                "epenthetic-vowel", "lone-consonant"}) {
            if (!seen.count(key)) {
                fail(section.line, std::string("[syllables] lacks '") + key + "'");
            }
        }
    }

    void parseGrids() {
        std::set<GroupId> seen;
        for (const auto& section : sections_) {
            if (section.name.rfind("grid ", 0) != 0) {
                continue;
            }
            const Statement header{section.line, {}};
            const std::string name(core::text::trim(std::string_view(section.name).substr(5)));
            const GroupId g = groupNamed(header, name, SegmentKind::Consonant, "grid");
            seen.insert(g);
            std::array<int, 4> rowLine{};
            for (const auto& st : section.statements) {
                expectFields(st, 4, "'LEFT CELL-I CELL-A CELL-U' (LEFT one of # I A U)");
                const auto left = parseContextLetter(st.fields[0]);
                if (!left) {
                    fail(st.line, "row label must be #, I, A or U, found '" + st.fields[0] + "'");
                }
                const auto row = static_cast<size_t>(*left);
                if (rowLine[row] != 0) {
                    fail(st.line, "row '" + st.fields[0] + "' already given at line " +
                                      std::to_string(rowLine[row]));
                }
                rowLine[row] = st.line;
                for (size_t c = 0; c < 3; ++c) {
                    t_.groups_[g].grid[row][c] =
                        visemeNamed(st, st.fields[c + 1], VisemeClass::Consonant, "grid cell");
                }
            }
            for (size_t row = 0; row < 4; ++row) {
                if (rowLine[row] == 0) {
                    fail(section.line, "[" + section.name + "] lacks row '" +
                                           contextClassLetter(static_cast<ContextClass>(row)) +
                                           "'");
                }
            }
        }
        for (GroupId g = 0; g < static_cast<GroupId>(t_.groups_.size()); ++g) {
            if (t_.groups_[g].kind == SegmentKind::Consonant && !seen.count(g)) {
                fail(0, "consonant group '" + t_.groups_[g].representative + "' has no [grid " +
                            t_.groups_[g].representative + "]");
            }
        }
    }

    // Optional: the visemes a lip reader must see whole, one or more names a line.
    void parseLipReading() {
        t_.lipReadingKey_.assign(t_.visemes_.size(), false);
        for (const auto& st : optionalSection("lip-reading")) {
            for (const auto& name : st.fields) {
                const auto id = t_.findViseme(name);
                if (!id) {
                    fail(st.line, "unknown viseme '" + name + "' in [lip-reading]");
                }
                t_.lipReadingKey_[*id] = true;
            }
        }
    }

    void checkEveryVisemeUsed() const {
        for (VisemeId v = 0; v < static_cast<VisemeId>(t_.visemes_.size()); ++v) {
            if (!used_.count(v)) {
                fail(require("visemes").line, "viseme '" + t_.visemes_[v].name +
                                                  "' is never chosen by any grid or vowel rule");
            }
        }
    }

    void requireEveryVowelGroup(const std::set<GroupId>& seen, const Section& section,
                                const std::string& where) const {
        for (GroupId g = 0; g < static_cast<GroupId>(t_.groups_.size()); ++g) {
            if (t_.groups_[g].kind == SegmentKind::Vowel && !seen.count(g)) {
                fail(section.line,
                     where + " has no row for vowel group '" + t_.groups_[g].representative + "'");
            }
        }
    }

    const std::vector<Statement>& optionalSection(const std::string& name) const {
        static const std::vector<Statement> kNone;
        for (const auto& s : sections_) {
            if (s.name == name) {
                return s.statements;
            }
        }
        return kNone;
    }

    std::string source_;
    std::vector<Section> sections_;
    std::map<GroupId, ContextClass> extremeClass_;
    mutable std::set<VisemeId> used_;
    PhoneticTables t_;
};

PhoneticTables PhoneticTables::load(const std::filesystem::path& path) {
    const std::string content = core::text::decodeTextFile(core::readFile(path), path.string());
    return parse(content, path.string());
}

PhoneticTables PhoneticTables::parse(std::string_view content, const std::string& sourceName) {
    return TablesParser(sourceName).parse(content);
}

std::optional<VisemeId> PhoneticTables::findViseme(std::string_view name) const {
    for (VisemeId v = 0; v < static_cast<VisemeId>(visemes_.size()); ++v) {
        if (visemes_[v].name == name) {
            return v;
        }
    }
    return std::nullopt;
}

std::optional<GroupId> PhoneticTables::findGroup(std::string_view representative) const {
    for (GroupId g = 0; g < static_cast<GroupId>(groups_.size()); ++g) {
        if (groups_[g].representative == representative) {
            return g;
        }
    }
    return std::nullopt;
}

std::optional<PhoneId> PhoneticTables::findPhone(std::string_view symbol) const {
    const std::string key = normalizePhoneSymbol(symbol);
    for (PhoneId p = 0; p < static_cast<PhoneId>(phones_.size()); ++p) {
        if (phones_[p].symbol == key) {
            return p;
        }
    }
    for (const auto& [alias, phone] : aliases_) {
        if (alias == key) {
            return phone;
        }
    }
    return std::nullopt;
}

std::vector<std::string> PhoneticTables::acceptedSymbols() const {
    std::vector<std::string> out;
    for (const auto& p : phones_) {
        out.push_back(p.symbol);
    }
    for (const auto& a : aliases_) {
        out.push_back(a.first);
    }
    return out;
}

VisemeId PhoneticTables::consonantViseme(GroupId group, ContextClass left,
                                         ContextClass right) const {
    return groups_[group].grid[static_cast<size_t>(left)][static_cast<size_t>(rightColumn(right))];
}

}  // namespace rosto::synth
