#include "rosto/tts_bridge/normalize.hpp"

#include <algorithm>
#include <array>
#include <functional>
#include <map>
#include <optional>
#include <regex>
#include <set>

#include "normalizer_rules.hpp"
#include "normalizer_words.hpp"
#include "rosto/core/error.hpp"
#include "rosto/core/file_io.hpp"
#include "rosto/core/text.hpp"

namespace rosto::tts_bridge {

using namespace words;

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

// A line's values for its key: the rest of the line as one phrase (count 0), or its words,
// as many as the key takes; an abbreviation's expansion is the rest of the line.
std::vector<std::string> valuesOf(const core::text::Line& line,
                                  const std::vector<std::string_view>& fields,
                                  const std::string& key, int count, const std::string& source) {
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
    return values;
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
        known->second.set(*words, valuesOf(line, fields, key, count, source));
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
