#include "rosto/tts_bridge/normalize.hpp"

#include <algorithm>
#include <array>
#include <functional>
#include <map>
#include <optional>
#include <regex>
#include <set>

#include "rosto/core/error.hpp"
#include "rosto/core/file_io.hpp"
#include "rosto/core/text.hpp"

namespace rosto::tts_bridge {

struct Normalizer::Words {
    std::array<std::string, 10> units, tens, hundreds;
    std::array<std::string, 10> teens;
    std::array<std::string, 3> unitsFeminine;  // [1] uma, [2] duas
    std::string hundred, thousand, million, millions, billion, billions;
    std::array<std::string, 10> ordinalUnits, ordinalTens, ordinalHundreds;
    std::string ordinalThousand;
    std::array<std::string, 12> months;
    std::string firstDay, of, and_;
    std::array<std::string, 2> currency, cents, hour, minute;  // singular, plural
    std::string percent, decimalComma, minus, numberSign;
    std::array<std::string, 26> letters;
    std::vector<std::pair<std::string, std::string>> abbreviations;
    std::set<std::string> feminine, masculine;
    std::vector<std::string> feminineEndings;
};

namespace {

constexpr int kFormatVersion = 1;

// The words file: each key, how many words it takes (0: the rest of the line as one phrase;
// -1: any number, and the key may repeat), and where they go.
using Setter = std::function<void(Normalizer::Words&, const std::vector<std::string>&)>;
struct Key {
    int count;
    Setter set;
};

template <size_t N>
Setter list(std::array<std::string, N> Normalizer::Words::*field) {
    return [field](Normalizer::Words& w, const std::vector<std::string>& v) {
        for (size_t i = 0; i < N; ++i) {
            (w.*field)[i] = v[i] == "-" ? "" : v[i];
        }
    };
}

Setter phrase(std::string Normalizer::Words::*field) {
    return [field](Normalizer::Words& w, const std::vector<std::string>& v) { w.*field = v[0]; };
}

const std::map<std::string, Key>& keys() {
    using W = Normalizer::Words;
    static const std::map<std::string, Key> k = {
        {"units", {10, list(&W::units)}},
        {"units-feminine", {3, list(&W::unitsFeminine)}},
        {"teens", {10, list(&W::teens)}},
        {"tens", {10, list(&W::tens)}},
        {"hundreds", {10, list(&W::hundreds)}},
        {"hundred", {0, phrase(&W::hundred)}},
        {"thousand", {0, phrase(&W::thousand)}},
        {"million", {0, phrase(&W::million)}},
        {"millions", {0, phrase(&W::millions)}},
        {"billion", {0, phrase(&W::billion)}},
        {"billions", {0, phrase(&W::billions)}},
        {"ordinal-units", {10, list(&W::ordinalUnits)}},
        {"ordinal-tens", {10, list(&W::ordinalTens)}},
        {"ordinal-hundreds", {10, list(&W::ordinalHundreds)}},
        {"ordinal-thousand", {0, phrase(&W::ordinalThousand)}},
        {"months", {12, list(&W::months)}},
        {"first-day", {0, phrase(&W::firstDay)}},
        {"of", {0, phrase(&W::of)}},
        {"and", {0, phrase(&W::and_)}},
        {"currency", {2, list(&W::currency)}},
        {"cents", {2, list(&W::cents)}},
        {"hour", {2, list(&W::hour)}},
        {"minute", {2, list(&W::minute)}},
        {"percent", {0, phrase(&W::percent)}},
        {"decimal-comma", {0, phrase(&W::decimalComma)}},
        {"minus", {0, phrase(&W::minus)}},
        {"number-sign", {0, phrase(&W::numberSign)}},
        {"letters", {26, list(&W::letters)}},
        {"abbreviation",
         {-1, [](W& w,
                 const std::vector<std::string>& v) { w.abbreviations.emplace_back(v[0], v[1]); }}},
        {"feminine",
         {-1,
          [](W& w, const std::vector<std::string>& v) { w.feminine.insert(v.begin(), v.end()); }}},
        {"masculine",
         {-1,
          [](W& w, const std::vector<std::string>& v) { w.masculine.insert(v.begin(), v.end()); }}},
        {"feminine-endings",
         {-1,
          [](W& w, const std::vector<std::string>& v) {
              w.feminineEndings.insert(w.feminineEndings.end(), v.begin(), v.end());
          }}},
    };
    return k;
}

bool isAsciiLetters(std::string_view s) {
    return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
        return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
    });
}

bool isWordByte(char c) {
    const auto u = static_cast<unsigned char>(c);
    return (u >= '0' && u <= '9') || (u >= 'A' && u <= 'Z') || (u >= 'a' && u <= 'z') || u >= 0x80;
}

bool isDigit(char c) {
    return c >= '0' && c <= '9';
}

// The word after `pos` (skipping blanks), lower-cased, for gender agreement.
std::string nextWord(std::string_view text, size_t pos) {
    while (pos < text.size() && (text[pos] == ' ' || text[pos] == '\t')) {
        ++pos;
    }
    size_t end = pos;
    while (end < text.size() && isWordByte(text[end]) && !isDigit(text[end])) {
        ++end;
    }
    return core::text::lowerAscii(std::string(text.substr(pos, end - pos)));
}

bool endsWith(const std::string& s, std::string_view suffix) {
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The value of the digits of `s` (grouping points skipped). Callers read at most 12 digits as a
// number; beyond that the value saturates instead of overflowing.
long long parseGrouped(const std::string& s) {
    constexpr long long kSaturated = 999'999'999'999'999LL;
    long long v = 0;
    for (const char c : s) {
        if (isDigit(c)) {
            v = v > kSaturated / 10 ? kSaturated : v * 10 + (c - '0');
        }
    }
    return v;
}

size_t digitCount(const std::string& s) {
    return static_cast<size_t>(std::count_if(s.begin(), s.end(), isDigit));
}

bool exactMillions(long long n) {
    return n >= 1000000 && n % 1000000 == 0;
}

std::string join(const std::string& a, const std::string& separator, const std::string& b) {
    return a.empty() ? b : b.empty() ? a : a + separator + b;
}

// join(s, " ", word) in place: words appended one by one cost linear time, not quadratic (a
// 20 000-digit code read digit by digit).
void appendWord(std::string& s, const std::string& word) {
    if (!word.empty() && !s.empty()) {
        s += ' ';
    }
    s += word;
}

// Digits one by one ("sete sete"); anything else in `digits` is skipped.
std::string spellDigits(const Normalizer::Words& w, std::string_view digits) {
    std::string s;
    for (const char c : digits) {
        if (isDigit(c)) {
            appendWord(s, w.units[c - '0']);
        }
    }
    return s;
}

}  // namespace

Normalizer Normalizer::load(const std::filesystem::path& file) {
    const std::string name = file.string();
    return parse(core::text::decodeTextFile(core::readFile(file), name), name);
}

Normalizer Normalizer::parse(std::string_view content, const std::string& source) {
    auto words = std::make_shared<Words>();
    std::map<std::string, int> seen;
    bool sawVersion = false;
    for (const auto& line : core::text::statementLines(content)) {
        const auto fields = core::text::splitFields(line.text);
        const std::string key(fields[0]);
        if (!sawVersion) {
            if (key != "normalizer" || fields.size() != 2 ||
                fields[1] != std::to_string(kFormatVersion)) {
                throw core::InputError(source, line.number,
                                       "expected 'normalizer " + std::to_string(kFormatVersion) +
                                           "' as the first line");
            }
            sawVersion = true;
            continue;
        }
        const auto known = keys().find(key);
        if (known == keys().end()) {
            std::string names;
            for (const auto& [name, _] : keys()) {
                names += (names.empty() ? "" : ", ") + name;
            }
            throw core::InputError(source, line.number,
                                   "unknown key '" + key + "'; expected one of " + names);
        }
        const int count = known->second.count;
        if (count >= 0 && seen.count(key)) {
            throw core::InputError(
                source, line.number,
                key + ": given twice (first at line " + std::to_string(seen[key]) + ")");
        }
        seen.emplace(key, line.number);
        std::vector<std::string> values;
        if (count == 0) {
            const std::string rest(core::text::trim(line.text.substr(fields[0].size())));
            if (rest.empty()) {
                throw core::InputError(source, line.number, key + ": expected a word or phrase");
            }
            values.push_back(rest);
        } else {
            for (size_t i = 1; i < fields.size(); ++i) {
                values.emplace_back(fields[i]);
            }
            const bool fits = count > 0               ? values.size() == static_cast<size_t>(count)
                              : key == "abbreviation" ? values.size() >= 2
                                                      : !values.empty();
            if (!fits) {
                throw core::InputError(
                    source, line.number,
                    key + ": expected " +
                        (count > 0               ? std::to_string(count) + " words ('-' for none)"
                         : key == "abbreviation" ? std::string("ABBREVIATION EXPANSION")
                                                 : std::string("at least one word")) +
                        ", found " + std::to_string(values.size()));
            }
            if (key == "abbreviation") {
                if (!isAsciiLetters(values[0])) {
                    throw core::InputError(source, line.number,
                                           "abbreviation: '" + values[0] +
                                               "' must be letters A-Z or a-z, without the point");
                }
                const auto after =
                    static_cast<size_t>(fields[1].data() - line.text.data()) + fields[1].size();
                const std::string expansion(core::text::trim(line.text.substr(after)));
                values = {values[0], expansion};
            }
        }
        known->second.set(*words, values);
    }
    if (!sawVersion) {
        throw core::InputError(source, 0, "empty: expected 'normalizer 1' and the word lists");
    }
    std::string missing;
    for (const auto& [name, key] : keys()) {
        if (!seen.count(name) && key.count >= 0) {
            missing += (missing.empty() ? "" : ", ") + name;
        }
    }
    if (!missing.empty()) {
        throw core::InputError(source, 0, "missing: " + missing);
    }
    return Normalizer(std::move(words));
}

std::string Normalizer::cardinal(long long n, Gender gender) const {
    const Words& w = *words_;
    const auto unit = [&](int u, Gender g) {
        return g == Gender::Feminine && (u == 1 || u == 2) ? w.unitsFeminine[u] : w.units[u];
    };
    const auto below100 = [&](int v, Gender g) {
        if (v < 10) {
            return unit(v, g);
        }
        if (v < 20) {
            return w.teens[v - 10];
        }
        return v % 10 == 0 ? w.tens[v / 10] : w.tens[v / 10] + " " + w.and_ + " " + unit(v % 10, g);
    };
    const auto below1000 = [&](int v, Gender g) {
        if (v == 100) {
            return w.hundred;
        }
        std::string s;
        if (v >= 100) {
            s = w.hundreds[v / 100];
            if (g == Gender::Feminine && v >= 200 && endsWith(s, "os")) {
                s.replace(s.size() - 2, 2, "as");  // duzentas, quinhentas; "cento" has none
            }
        }
        return v % 100 == 0 ? s : join(s, " " + w.and_ + " ", below100(v % 100, g));
    };
    if (n < 0) {
        // the magnitude as text: negating the most negative value would overflow
        const std::string digits = std::to_string(n).substr(1);
        return w.minus + " " +
               (digits.size() > 12 ? spellDigits(w, digits) : cardinal(std::stoll(digits), gender));
    }
    if (n == 0) {
        return w.units[0];
    }
    if (n > 999999999999LL) {
        return spellDigits(w, std::to_string(n));
    }
    struct Group {
        int value;
        std::string words;
    };
    std::vector<Group> groups;
    const int billions = static_cast<int>(n / 1000000000);
    const int millions = static_cast<int>(n / 1000000 % 1000);
    const int thousands = static_cast<int>(n / 1000 % 1000);
    const int units = static_cast<int>(n % 1000);
    if (billions) {
        groups.push_back(
            {billions, billions == 1 ? w.billion
                                     : below1000(billions, Gender::Masculine) + " " + w.billions});
    }
    if (millions) {
        groups.push_back(
            {millions, millions == 1 ? w.million
                                     : below1000(millions, Gender::Masculine) + " " + w.millions});
    }
    if (thousands) {
        groups.push_back({thousands, thousands == 1
                                         ? w.thousand
                                         : below1000(thousands, gender) + " " + w.thousand});
    }
    if (units) {
        groups.push_back({units, below1000(units, gender)});
    }
    std::string s = groups[0].words;
    for (size_t i = 1; i < groups.size(); ++i) {
        // "mil e duzentos", "mil e cinquenta" but "mil duzentos e trinta": "e" before a last
        // group that is below a hundred or a round hundred.
        const bool last = i + 1 == groups.size();
        const int v = groups[i].value;
        s += (last && (v < 100 || v % 100 == 0)) ? " " + w.and_ + " " : " ";
        s += groups[i].words;
    }
    return s;
}

std::string Normalizer::ordinal(int n, Gender gender) const {
    const Words& w = *words_;
    std::vector<std::string> parts;
    if (n >= 1000) {
        parts.push_back(n / 1000 == 1 ? w.ordinalThousand
                                      : cardinal(n / 1000) + " " + w.ordinalThousand);
    }
    if (n / 100 % 10) {
        parts.push_back(w.ordinalHundreds[n / 100 % 10]);
    }
    if (n / 10 % 10) {
        parts.push_back(w.ordinalTens[n / 10 % 10]);
    }
    if (n % 10) {
        parts.push_back(w.ordinalUnits[n % 10]);
    }
    std::string s;
    for (auto part : parts) {
        if (gender == Gender::Feminine && !part.empty() && part.back() == 'o') {
            part.back() = 'a';
        }
        appendWord(s, part);
    }
    return s;
}

Gender Normalizer::genderOf(const std::string& noun) const {
    const Words& w = *words_;
    if (w.masculine.count(noun)) {
        return Gender::Masculine;
    }
    if (w.feminine.count(noun)) {
        return Gender::Feminine;
    }
    for (const auto& suffix : w.feminineEndings) {
        if (endsWith(noun, suffix) && noun.size() > 2) {
            return Gender::Feminine;
        }
    }
    return Gender::Masculine;
}

namespace {

// One pattern of written text and how to read it; tried only at a token's start whose first
// byte it can begin with, on a bounded window (no pattern needs more), so the cost does not grow
// with the input and no regex runs over unbounded text.
struct Rule {
    std::array<bool, 256> startsWith{};
    std::regex pattern;
    // The replacement, or nullopt to let later rules try (e.g. an impossible date).
    std::function<std::optional<std::string>(const Normalizer&, const Normalizer::Words&,
                                             const std::smatch&, std::string_view rest)>
        expand;
};

constexpr size_t kWindowBytes = 64;
// More digits than any pattern reads as a number (grouped billions have 12).
constexpr size_t kLongestNumberDigits = 32;

std::array<bool, 256> startSet(std::string_view chars, bool digits) {
    std::array<bool, 256> set{};
    for (const char c : chars) {
        set[static_cast<unsigned char>(c)] = true;
    }
    for (char c = '0'; digits && c <= '9'; ++c) {
        set[static_cast<unsigned char>(c)] = true;
    }
    return set;
}

// Decimal part after the comma: leading zeros one by one, then the rest as a number.
std::string decimalPart(const Normalizer& n, const Normalizer::Words& w,
                        const std::string& digits) {
    std::string s;
    size_t i = 0;
    while (i + 1 < digits.size() && digits[i] == '0') {
        appendWord(s, w.units[0]);
        ++i;
    }
    if (digits.size() - i > 3) {
        return join(s, " ", spellDigits(w, digits.substr(i)));
    }
    return join(s, " ", n.cardinal(parseGrouped(digits.substr(i))));
}

std::string numberWords(const Normalizer& n, const Normalizer::Words& w, const std::string& integer,
                        const std::string& decimals, Gender g) {
    if (digitCount(integer) > 12 ||
        (integer.size() > 1 && integer[0] == '0' && integer.find('.') == std::string::npos)) {
        return spellDigits(w, integer);  // beyond billions, or a code with leading zeros
    }
    std::string s = n.cardinal(parseGrouped(integer), decimals.empty() ? g : Gender::Masculine);
    if (!decimals.empty()) {
        s += " " + w.decimalComma + " " + decimalPart(n, w, decimals);
    }
    return s;
}

std::string letterName(const Normalizer::Words& w, char c) {
    if (c >= 'A' && c <= 'Z') {
        return w.letters[static_cast<size_t>(c - 'A')];
    }
    if (c >= 'a' && c <= 'z') {
        return w.letters[static_cast<size_t>(c - 'a')];
    }
    return isDigit(c) ? w.units[c - '0'] : "";
}

}  // namespace

struct Normalizer::Rules {
    std::vector<Rule> all;
};

namespace {

using Match = const std::smatch&;
using Result = std::optional<std::string>;

std::vector<Rule> makeRules(const Normalizer::Words& words) {
    const std::string number = R"((\d{1,3}(?:\.\d{3})+|\d+))";
    std::vector<std::string> abbreviations;
    for (const auto& [abbreviation, _] : words.abbreviations) {
        abbreviations.push_back(abbreviation);  // letters only: checked when the file was read
    }
    // The longest first, so "Sra." is not read as "Sr" + "a.".
    std::stable_sort(
        abbreviations.begin(), abbreviations.end(),
        [](const std::string& a, const std::string& b) { return a.size() > b.size(); });
    std::string alternatives;
    std::string abbreviationStarts;
    for (const auto& a : abbreviations) {
        alternatives += (alternatives.empty() ? "" : "|") + a;
        abbreviationStarts += a[0];
    }
    std::vector<Rule> r;
    // money: R$ 1.234,56
    r.push_back(
        {startSet("R", false), std::regex(R"(R\$\s?)" + number + R"((?:,(\d{1,2}))?)"),
         [](const Normalizer& n, const Normalizer::Words& w, Match m, std::string_view) -> Result {
             if (digitCount(m[1]) > 12) {  // beyond billions: the digits, as a person reads them
                 return spellDigits(w, m[1].str()) + " " + w.currency[1];
             }
             const long long reais = parseGrouped(m[1]);
             std::string cents = m[2];
             if (cents.size() == 1) {
                 cents += '0';
             }
             const long long c = cents.empty() ? 0 : parseGrouped(cents);
             std::string s;
             if (reais > 0 || c == 0) {
                 s = n.cardinal(reais) + (exactMillions(reais) ? " " + w.of : "") + " " +
                     w.currency[reais == 1 ? 0 : 1];
             }
             if (c > 0) {
                 s = join(s, " " + w.and_ + " ", n.cardinal(c) + " " + w.cents[c == 1 ? 0 : 1]);
             }
             return s;
         }});
    // CPF: 123.456.789-09, digit by digit in its groups
    r.push_back(
        {startSet("", true), std::regex(R"((\d{3})\.(\d{3})\.(\d{3})-(\d{2}))"),
         [](const Normalizer&, const Normalizer::Words& w, Match m, std::string_view) -> Result {
             return spellDigits(w, m[1].str()) + ", " + spellDigits(w, m[2].str()) + ", " +
                    spellDigits(w, m[3].str()) + ", " + spellDigits(w, m[4].str());
         }});
    // phone: (11) 98765-4321
    r.push_back(
        {startSet("(", true), std::regex(R"((?:\((\d{2})\)\s?)?(\d{4,5})-(\d{4}))"),
         [](const Normalizer&, const Normalizer::Words& w, Match m, std::string_view) -> Result {
             const std::string area = m[1].matched ? spellDigits(w, m[1].str()) + ", " : "";
             return area + spellDigits(w, m[2].str()) + ", " + spellDigits(w, m[3].str());
         }});
    // date: 13/12/2026, 13/12
    r.push_back(
        {startSet("", true), std::regex(R"((\d{1,2})/(\d{1,2})(?:/(\d{4}|\d{2}))?)"),
         [](const Normalizer& n, const Normalizer::Words& w, Match m, std::string_view) -> Result {
             const int day = std::stoi(m[1]);
             const int month = std::stoi(m[2]);
             if (day < 1 || day > 31 || month < 1 || month > 12) {
                 return std::nullopt;
             }
             std::string s = (day == 1 ? w.firstDay : n.cardinal(day)) + " " + w.of + " " +
                             w.months[static_cast<size_t>(month - 1)];
             if (m[3].matched) {
                 long long year = std::stoll(m[3]);
                 if (m[3].length() == 2) {  // a kiosk's dates are near today: 00-69 → 20xx
                     year += year < 70 ? 2000 : 1900;
                 }
                 s += " " + w.of + " " + n.cardinal(year);
             }
             return s;
         }});
    // time: 14h30, 14h, 14:30
    r.push_back(
        {startSet("", true), std::regex(R"((\d{1,2})(?:h(\d{2})?|:(\d{2})))"),
         [](const Normalizer& n, const Normalizer::Words& w, Match m, std::string_view) -> Result {
             const int h = std::stoi(m[1]);
             const std::string minutes = m[2].matched ? m[2].str() : m[3].str();
             const int min = minutes.empty() ? 0 : std::stoi(minutes);
             if (h > 23 || min > 59) {
                 return std::nullopt;
             }
             std::string s =
                 n.cardinal(h, Gender::Feminine) + " " + w.hour[h == 1 || h == 0 ? 0 : 1];
             if (min > 0) {
                 s += " " + w.and_ + " " + n.cardinal(min) + " " + w.minute[min == 1 ? 0 : 1];
             }
             return s;
         }});
    // percentage: 15%, 2,5 %
    r.push_back(
        {startSet("", true), std::regex(number + R"((?:,(\d+))?\s?%)"),
         [](const Normalizer& n, const Normalizer::Words& w, Match m, std::string_view) -> Result {
             return numberWords(n, w, m[1], m[2], Gender::Masculine) + " " + w.percent;
         }});
    // ordinal: 1º, 2ª
    r.push_back(
        {startSet("", true), std::regex(R"((\d{1,4})(º|ª))"),
         [](const Normalizer& n, const Normalizer::Words&, Match m, std::string_view) -> Result {
             return n.ordinal(std::stoi(m[1]), m[2] == "ª" ? Gender::Feminine : Gender::Masculine);
         }});
    // nº 5, n.º 5
    r.push_back({startSet("nN", false), std::regex(R"([nN]\.?º)"),
                 [](const Normalizer&, const Normalizer::Words& w, Match,
                    std::string_view) -> Result { return w.numberSign; }});
    // abbreviations of the words file
    if (!alternatives.empty()) {
        r.push_back({startSet(abbreviationStarts, false), std::regex("(" + alternatives + R"()\.)"),
                     [](const Normalizer&, const Normalizer::Words& w, Match m,
                        std::string_view) -> Result {
                         for (const auto& [abbreviation, expansion] : w.abbreviations) {
                             if (m[1] == abbreviation) {
                                 return expansion;
                             }
                         }
                         return std::nullopt;
                     }});
    }
    // flight and booking codes: LA3456, XK7P2Q (capitals and digits, both present)
    r.push_back(
        {startSet("ABCDEFGHIJKLMNOPQRSTUVWXYZ", true), std::regex(R"([A-Z0-9]{3,8})"),
         [](const Normalizer&, const Normalizer::Words& w, Match m, std::string_view) -> Result {
             const std::string code = m[0];
             const bool letters =
                 std::any_of(code.begin(), code.end(), [](char c) { return c >= 'A' && c <= 'Z'; });
             if (!letters || !std::any_of(code.begin(), code.end(), isDigit)) {
                 return std::nullopt;
             }
             std::string s;
             for (const char c : code) {
                 appendWord(s, letterName(w, c));
             }
             return s;
         }});
    // plain numbers, with the gender of the noun that follows: 2 pessoas, 200 reais, 3,5
    r.push_back({startSet("-", true), std::regex(R"((-?))" + number + R"((?:,(\d+))?)"),
                 [](const Normalizer& n, const Normalizer::Words& w, Match m,
                    std::string_view rest) -> Result {
                     const Gender g = n.genderOf(nextWord(rest, 0));
                     return (m[1].length() > 0 ? w.minus + " " : std::string()) +
                            numberWords(n, w, m[2], m[3], g);
                 }});
    return r;
}

}  // namespace

Normalizer::Normalizer(std::shared_ptr<const Words> words)
    : words_(std::move(words)), rules_(std::make_shared<Rules>(Rules{makeRules(*words_)})) {}

std::pair<size_t, size_t> NormalizedText::originalSpan(size_t offset, size_t length) const {
    size_t begin = std::string::npos;
    size_t end = 0;
    for (const auto& p : pieces) {
        const bool overlaps = p.textOffset < offset + std::max<size_t>(length, 1) &&
                              offset < p.textOffset + p.textLength;
        if (!overlaps) {
            continue;
        }
        if (p.textLength == p.originalLength) {  // copied verbatim: map byte for byte
            const size_t from = std::max(offset, p.textOffset) - p.textOffset + p.originalOffset;
            const size_t to = std::min(offset + length, p.textOffset + p.textLength) -
                              p.textOffset + p.originalOffset;
            begin = std::min(begin, from);
            end = std::max(end, to);
        } else {  // expanded: the whole original token
            begin = std::min(begin, p.originalOffset);
            end = std::max(end, p.originalOffset + p.originalLength);
        }
    }
    if (begin == std::string::npos) {
        return {offset, length};
    }
    return {begin, end - begin};
}

NormalizedText Normalizer::normalize(std::string_view text) const {
    if (text.size() > kMaxUtteranceTextBytes) {
        throw core::InputError(
            "the text", 0,
            std::to_string(text.size()) + " bytes, longer than one utterance may be (" +
                std::to_string(kMaxUtteranceTextBytes) + " bytes); split it into sentences");
    }
    NormalizedText out;
    const std::string input(text);
    size_t verbatimStart = 0;
    const auto flushVerbatim = [&](size_t upTo) {
        if (upTo > verbatimStart) {
            out.pieces.push_back(
                {out.text.size(), upTo - verbatimStart, verbatimStart, upTo - verbatimStart});
            out.text.append(input, verbatimStart, upTo - verbatimStart);
        }
    };
    size_t i = 0;
    while (i < input.size()) {
        const bool boundary = i == 0 || !isWordByte(input[i - 1]);
        bool matched = false;
        const auto first = static_cast<unsigned char>(input[i]);
        size_t digits = 0;
        while (boundary && i + digits < input.size() && isDigit(input[i + digits])) {
            ++digits;
        }
        if (digits > kLongestNumberDigits) {
            // No pattern reads this many digits: a code or an account, read digit by digit.
            flushVerbatim(i);
            const std::string spelled =
                spellDigits(*words_, std::string_view(input).substr(i, digits));
            out.pieces.push_back({out.text.size(), spelled.size(), i, digits});
            out.text += spelled;
            i += digits;
            verbatimStart = i;
            continue;
        }
        const auto windowEnd =
            input.cbegin() + static_cast<long>(std::min(input.size(), i + kWindowBytes));
        for (const Rule& rule : rules_->all) {
            if (!boundary) {
                break;
            }
            if (!rule.startsWith[first]) {
                continue;
            }
            std::smatch m;
            if (!std::regex_search(input.cbegin() + static_cast<long>(i), windowEnd, m,
                                   rule.pattern, std::regex_constants::match_continuous)) {
                continue;
            }
            const size_t length = static_cast<size_t>(m.length(0));
            const size_t after = i + length;
            // The token must end at a word boundary ("14h30" but not "14horas").
            if (after < input.size() && isWordByte(input[after]) && isWordByte(input[after - 1])) {
                continue;
            }
            const auto replacement =
                rule.expand(*this, *words_, m, std::string_view(input).substr(after));
            if (!replacement) {
                continue;
            }
            flushVerbatim(i);
            out.pieces.push_back({out.text.size(), replacement->size(), i, length});
            out.text += *replacement;
            i = after;
            verbatimStart = i;
            matched = true;
            break;
        }
        if (!matched) {
            ++i;
        }
    }
    flushVerbatim(input.size());
    return out;
}

}  // namespace rosto::tts_bridge
