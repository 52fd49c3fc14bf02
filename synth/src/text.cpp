#include "rosto/synth/text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "rosto/synth/error.hpp"

namespace rosto::text {

std::vector<Line> splitLines(std::string_view content) {
    std::vector<Line> lines;
    int number = 1;
    size_t begin = 0;
    for (size_t i = 0; i < content.size(); ++i) {
        const char c = content[i];
        if (c == '\n' || c == '\r') {
            lines.push_back({number++, content.substr(begin, i - begin)});
            if (c == '\r' && i + 1 < content.size() && content[i + 1] == '\n') {
                ++i;
            }
            begin = i + 1;
        }
    }
    if (begin < content.size()) {
        lines.push_back({number, content.substr(begin)});
    }
    return lines;
}

namespace {
bool isBlank(char c) {
    return c == ' ' || c == '\t' || c == '\v' || c == '\f';
}
}  // namespace

std::vector<Line> statementLines(std::string_view content) {
    std::vector<Line> out;
    for (const auto& line : splitLines(content)) {
        const std::string_view body = trim(line.text);
        if (!body.empty() && body.front() != ';') {
            out.push_back({line.number, body});
        }
    }
    return out;
}

std::vector<std::string_view> splitFields(std::string_view line) {
    std::vector<std::string_view> fields;
    size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && isBlank(line[i])) {
            ++i;
        }
        const size_t begin = i;
        while (i < line.size() && !isBlank(line[i])) {
            ++i;
        }
        if (i > begin) {
            fields.push_back(line.substr(begin, i - begin));
        }
    }
    return fields;
}

std::string_view trim(std::string_view s) {
    size_t b = 0;
    size_t e = s.size();
    while (b < e && (isBlank(s[b]) || s[b] == '\r' || s[b] == '\n')) {
        ++b;
    }
    while (e > b && (isBlank(s[e - 1]) || s[e - 1] == '\r' || s[e - 1] == '\n')) {
        --e;
    }
    return s.substr(b, e - b);
}

namespace {

// Decodes one UTF-8 sequence at `i`; returns the code point and advances `i`, or -1 if invalid.
int32_t decodeOne(std::string_view s, size_t& i) {
    const auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned char b0 = byte(i);
    int length = 0;
    int32_t cp = 0;
    if (b0 < 0x80) {
        ++i;
        return b0;
    } else if ((b0 & 0xE0) == 0xC0) {
        length = 2;
        cp = b0 & 0x1F;
    } else if ((b0 & 0xF0) == 0xE0) {
        length = 3;
        cp = b0 & 0x0F;
    } else if ((b0 & 0xF8) == 0xF0) {
        length = 4;
        cp = b0 & 0x07;
    } else {
        return -1;
    }
    if (i + static_cast<size_t>(length) > s.size()) {
        return -1;
    }
    for (int k = 1; k < length; ++k) {
        const unsigned char b = byte(i + static_cast<size_t>(k));
        if ((b & 0xC0) != 0x80) {
            return -1;
        }
        cp = (cp << 6) | (b & 0x3F);
    }
    // Reject overlong forms, surrogates and values beyond Unicode.
    static constexpr int32_t kMin[] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < kMin[length] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) {
        return -1;
    }
    i += static_cast<size_t>(length);
    return cp;
}

void appendUtf8(std::string& out, uint32_t cp) {
    if (cp < 0x80) {
        out += static_cast<char>(cp);
    } else if (cp < 0x800) {
        out += static_cast<char>(0xC0 | (cp >> 6));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        out += static_cast<char>(0xE0 | (cp >> 12));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (cp >> 18));
        out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    }
}

std::vector<int32_t> decodeAll(std::string_view s) {
    std::vector<int32_t> cps;
    size_t i = 0;
    while (i < s.size()) {
        const int32_t cp = decodeOne(s, i);
        if (cp < 0) {
            ++i;  // callers validate beforehand; keep going rather than loop forever
            continue;
        }
        cps.push_back(cp);
    }
    return cps;
}

int lineOfOffset(std::string_view s, size_t offset) {
    return 1 + static_cast<int>(std::count(s.begin(), s.begin() + static_cast<long>(offset), '\n'));
}

}  // namespace

std::optional<size_t> findInvalidUtf8(std::string_view s) {
    size_t i = 0;
    while (i < s.size()) {
        const size_t at = i;
        if (decodeOne(s, i) < 0) {
            return at;
        }
    }
    return std::nullopt;
}

std::string decodeTextFile(std::string_view bytes, const std::string& source) {
    const auto starts = [&](std::string_view prefix) {
        return bytes.substr(0, prefix.size()) == prefix;
    };
    if (starts("\xEF\xBB\xBF")) {
        bytes.remove_prefix(3);
    } else if (starts("\xFF\xFE") || starts("\xFE\xFF")) {
        const bool little = starts("\xFF\xFE");
        bytes.remove_prefix(2);
        if (bytes.size() % 2 != 0) {
            throw InputError(source, 0, "UTF-16 text has an odd number of bytes (truncated file?)");
        }
        std::string out;
        out.reserve(bytes.size());
        int line = 1;
        for (size_t i = 0; i < bytes.size(); i += 2) {
            const auto lo = static_cast<unsigned char>(bytes[i + (little ? 0 : 1)]);
            const auto hi = static_cast<unsigned char>(bytes[i + (little ? 1 : 0)]);
            uint32_t unit = static_cast<uint32_t>(hi << 8 | lo);
            if (unit >= 0xD800 && unit <= 0xDBFF) {
                if (i + 3 >= bytes.size()) {
                    throw InputError(source, line, "UTF-16 text ends inside a surrogate pair");
                }
                const auto lo2 = static_cast<unsigned char>(bytes[i + 2 + (little ? 0 : 1)]);
                const auto hi2 = static_cast<unsigned char>(bytes[i + 2 + (little ? 1 : 0)]);
                const uint32_t low = static_cast<uint32_t>(hi2 << 8 | lo2);
                if (low < 0xDC00 || low > 0xDFFF) {
                    throw InputError(source, line, "invalid UTF-16 surrogate pair");
                }
                unit = 0x10000 + ((unit - 0xD800) << 10) + (low - 0xDC00);
                i += 2;
            } else if (unit >= 0xDC00 && unit <= 0xDFFF) {
                throw InputError(source, line, "invalid UTF-16 surrogate");
            }
            if (unit == '\n') {
                ++line;
            }
            appendUtf8(out, unit);
        }
        return out;
    }
    if (const auto bad = findInvalidUtf8(bytes)) {
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(bytes[*bad]));
        throw InputError(source, lineOfOffset(bytes, *bad),
                         std::string("invalid UTF-8 (byte ") + hex +
                             "); save the file as UTF-8 or UTF-16 with a byte-order mark");
    }
    return std::string(bytes);
}

std::optional<double> parseDecimal(std::string_view s) {
    if (s.empty()) {
        return std::nullopt;
    }
    size_t i = 0;
    size_t digitsBefore = 0;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') {
        ++i;
        ++digitsBefore;
    }
    if (i < s.size() && s[i] == '.') {
        ++i;
        size_t digitsAfter = 0;
        while (i < s.size() && s[i] >= '0' && s[i] <= '9') {
            ++i;
            ++digitsAfter;
        }
        if (digitsAfter == 0) {
            return std::nullopt;
        }
    }
    if (i != s.size() || digitsBefore == 0) {
        return std::nullopt;
    }
    double value = 0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(value)) {
        return std::nullopt;
    }
    return value;
}

namespace {

constexpr int32_t kCombiningTilde = 0x0303;

bool isCombining(int32_t cp) {
    return cp >= 0x0300 && cp <= 0x036F;
}

// Canonical combining class for the combining diacritics block, enough to order marks the way
// NFD does (below-marks, 220, before above-marks, 230).
int combiningClass(int32_t cp) {
    static constexpr std::pair<int32_t, int32_t> kBelow[] = {
        {0x0316, 0x0319}, {0x031C, 0x0320}, {0x0323, 0x0326}, {0x0329, 0x0333}, {0x0339, 0x033C},
        {0x0347, 0x0349}, {0x034D, 0x034E}, {0x0353, 0x0356}, {0x0359, 0x035A}};
    for (const auto& [lo, hi] : kBelow) {
        if (cp >= lo && cp <= hi) {
            return 220;
        }
    }
    if (cp == 0x0334 || cp == 0x0335 || cp == 0x0336 || cp == 0x0337 || cp == 0x0338) {
        return 1;  // overlays
    }
    return 230;
}

// Precomposed letters a Portuguese keyboard produces for nasal vowels.
int32_t baseOfTildeLetter(int32_t cp) {
    switch (cp) {
        case 0x00E3:
            return 'a';  // ã
        case 0x1EBD:
            return 'e';  // ẽ
        case 0x0129:
            return 'i';  // ĩ
        case 0x00F5:
            return 'o';  // õ
        case 0x0169:
            return 'u';  // ũ
        case 0x1EF9:
            return 'y';  // ỹ
        default:
            return 0;
    }
}

bool isDroppedMark(int32_t cp) {
    return cp == 0x0361 || cp == 0x035C ||  // tie bars
           cp == 0x02C8 || cp == 0x02CC ||  // primary, secondary stress
           cp == 0x02D0 || cp == 0x02D1;    // long, half-long
}

}  // namespace

std::string normalizePhoneSymbol(std::string_view symbol) {
    std::vector<int32_t> cps;
    for (const int32_t cp : decodeAll(symbol)) {
        if (isDroppedMark(cp)) {
            continue;
        }
        if (const int32_t base = baseOfTildeLetter(cp)) {
            cps.push_back(base);
            cps.push_back(kCombiningTilde);
        } else {
            cps.push_back(cp);
        }
    }
    // Order each run of combining marks by combining class (stable, as NFD does).
    for (size_t i = 0; i < cps.size();) {
        if (!isCombining(cps[i])) {
            ++i;
            continue;
        }
        size_t j = i;
        while (j < cps.size() && isCombining(cps[j])) {
            ++j;
        }
        std::stable_sort(
            cps.begin() + static_cast<long>(i), cps.begin() + static_cast<long>(j),
            [](int32_t a, int32_t b) { return combiningClass(a) < combiningClass(b); });
        i = j;
    }
    std::string out;
    for (const int32_t cp : cps) {
        appendUtf8(out, static_cast<uint32_t>(cp));
    }
    return out;
}

std::string formatMs(double ms) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.3f", ms);
    std::string s = buffer;
    while (!s.empty() && s.back() == '0') {
        s.pop_back();
    }
    if (!s.empty() && s.back() == '.') {
        s.pop_back();
    }
    if (s == "-0") {
        s = "0";
    }
    return s;
}

}  // namespace rosto::text
