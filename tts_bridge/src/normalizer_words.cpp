#include <algorithm>

#include "normalizer_words.hpp"
#include "rosto/core/text.hpp"

namespace rosto::tts_bridge::words {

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

std::string join(const std::string& a, const std::string& separator, const std::string& b) {
    return a.empty() ? b : b.empty() ? a : a + separator + b;
}

std::string spellDigits(const Normalizer::Words& w, std::string_view digits) {
    std::string s;
    for (const char c : digits) {
        if (isDigit(c)) {
            appendWord(s, w.units[c - '0']);
        }
    }
    return s;
}

}  // namespace rosto::tts_bridge::words
