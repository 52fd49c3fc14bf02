#include "normalizer_rules.hpp"

#include <algorithm>

namespace rosto::tts_bridge {

namespace {

using namespace words;
using Match = const std::smatch&;
using Result = std::optional<std::string>;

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

// money: R$ 1.234,56
Rule moneyRule(const std::string& number) {
    return {
        startSet("R", false), std::regex(R"(R\$\s?)" + number + R"((?:,(\d{1,2}))?)"),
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
        }};
}

// CPF: 123.456.789-09, digit by digit in its groups
Rule cpfRule() {
    return {startSet("", true), std::regex(R"((\d{3})\.(\d{3})\.(\d{3})-(\d{2}))"),
            [](const Normalizer&, const Normalizer::Words& w, Match m, std::string_view) -> Result {
                return spellDigits(w, m[1].str()) + ", " + spellDigits(w, m[2].str()) + ", " +
                       spellDigits(w, m[3].str()) + ", " + spellDigits(w, m[4].str());
            }};
}

// phone: (11) 98765-4321
Rule phoneRule() {
    return {startSet("(", true), std::regex(R"((?:\((\d{2})\)\s?)?(\d{4,5})-(\d{4}))"),
            [](const Normalizer&, const Normalizer::Words& w, Match m, std::string_view) -> Result {
                const std::string area = m[1].matched ? spellDigits(w, m[1].str()) + ", " : "";
                return area + spellDigits(w, m[2].str()) + ", " + spellDigits(w, m[3].str());
            }};
}

// date: 13/12/2026, 13/12
Rule dateRule() {
    return {
        startSet("", true), std::regex(R"((\d{1,2})/(\d{1,2})(?:/(\d{4}|\d{2}))?)"),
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
        }};
}

// time: 14h30, 14h, 14:30
Rule timeRule() {
    return {
        startSet("", true), std::regex(R"((\d{1,2})(?:h(\d{2})?|:(\d{2})))"),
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
        }};
}

// percentage: 15%, 2,5 %
Rule percentRule(const std::string& number) {
    return {
        startSet("", true), std::regex(number + R"((?:,(\d+))?\s?%)"),
        [](const Normalizer& n, const Normalizer::Words& w, Match m, std::string_view) -> Result {
            return numberWords(n, w, m[1], m[2], Gender::Masculine) + " " + w.percent;
        }};
}

// ordinal: 1º, 2ª
Rule ordinalRule() {
    return {startSet("", true), std::regex(R"((\d{1,4})(º|ª))"),
            [](const Normalizer& n, const Normalizer::Words&, Match m, std::string_view) -> Result {
                return n.ordinal(std::stoi(m[1]),
                                 m[2] == "ª" ? Gender::Feminine : Gender::Masculine);
            }};
}

// nº 5, n.º 5
Rule numberSignRule() {
    return {startSet("nN", false), std::regex(R"([nN]\.?º)"),
            [](const Normalizer&, const Normalizer::Words& w, Match, std::string_view) -> Result {
                return w.numberSign;
            }};
}

// abbreviations of the words file
Rule abbreviationRule(const std::string& alternatives, const std::string& abbreviationStarts) {
    return {startSet(abbreviationStarts, false), std::regex("(" + alternatives + R"()\.)"),
            [](const Normalizer&, const Normalizer::Words& w, Match m, std::string_view) -> Result {
                for (const auto& [abbreviation, expansion] : w.abbreviations) {
                    if (m[1] == abbreviation) {
                        return expansion;
                    }
                }
                return std::nullopt;
            }};
}

// flight and booking codes: LA3456, XK7P2Q (capitals and digits, both present)
Rule codeRule() {
    return {startSet("ABCDEFGHIJKLMNOPQRSTUVWXYZ", true), std::regex(R"([A-Z0-9]{3,8})"),
            [](const Normalizer&, const Normalizer::Words& w, Match m, std::string_view) -> Result {
                const std::string code = m[0];
                const bool letters = std::any_of(code.begin(), code.end(),
                                                 [](char c) { return c >= 'A' && c <= 'Z'; });
                if (!letters || !std::any_of(code.begin(), code.end(), isDigit)) {
                    return std::nullopt;
                }
                std::string s;
                for (const char c : code) {
                    appendWord(s, letterName(w, c));
                }
                return s;
            }};
}

// plain numbers, with the gender of the noun that follows: 2 pessoas, 200 reais, 3,5
Rule plainNumberRule(const std::string& number) {
    return {startSet("-", true), std::regex(R"((-?))" + number + R"((?:,(\d+))?)"),
            [](const Normalizer& n, const Normalizer::Words& w, Match m,
               std::string_view rest) -> Result {
                const Gender g = n.genderOf(nextWord(rest, 0));
                return (m[1].length() > 0 ? w.minus + " " : std::string()) +
                       numberWords(n, w, m[2], m[3], g);
            }};
}

}  // namespace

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
    std::vector<Rule> r = {moneyRule(number), cpfRule(),           phoneRule(),   dateRule(),
                           timeRule(),        percentRule(number), ordinalRule(), numberSignRule()};
    if (!alternatives.empty()) {
        r.push_back(abbreviationRule(alternatives, abbreviationStarts));
    }
    r.push_back(codeRule());
    r.push_back(plainNumberRule(number));
    return r;
}

}  // namespace rosto::tts_bridge
