#pragma once

// The normaliser's words (what the words file gives) and the small text helpers its number
// reading and its rules share: for normalize.cpp and normalizer_rules.cpp.

#include <array>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rosto/tts_bridge/normalize.hpp"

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

namespace words {

// Inline: the normaliser asks them of every byte it reads.
inline bool isWordByte(char c) {
    const auto u = static_cast<unsigned char>(c);
    return (u >= '0' && u <= '9') || (u >= 'A' && u <= 'Z') || (u >= 'a' && u <= 'z') || u >= 0x80;
}
inline bool isDigit(char c) {
    return c >= '0' && c <= '9';
}
// The word after `pos` (skipping blanks), lower-cased, for gender agreement.
std::string nextWord(std::string_view text, size_t pos);
bool endsWith(const std::string& s, std::string_view suffix);
// The value of the digits of `s` (grouping points skipped). Callers read at most 12 digits as a
// number; beyond that the value saturates instead of overflowing.
long long parseGrouped(const std::string& s);
size_t digitCount(const std::string& s);
inline bool exactMillions(long long n) {
    return n >= 1000000 && n % 1000000 == 0;
}
std::string join(const std::string& a, const std::string& separator, const std::string& b);
// join(s, " ", word) in place: words appended one by one cost linear time, not quadratic (a
// 20 000-digit code read digit by digit).
inline void appendWord(std::string& s, const std::string& word) {
    if (!word.empty() && !s.empty()) {
        s += ' ';
    }
    s += word;
}
// Digits one by one ("sete sete"); anything else in `digits` is skipped.
std::string spellDigits(const Normalizer::Words& w, std::string_view digits);

}  // namespace words
}  // namespace rosto::tts_bridge
