#include "rosto/core/text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "rosto/core/error.hpp"
#include "rosto/core/utf8.hpp"

namespace rosto::core::text {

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

int lineOfOffset(std::string_view s, size_t offset) {
    return 1 + static_cast<int>(std::count(s.begin(), s.begin() + static_cast<long>(offset), '\n'));
}

}  // namespace

std::optional<size_t> findInvalidUtf8(std::string_view s) {
    size_t i = 0;
    while (i < s.size()) {
        const size_t at = i;
        if (utf8::decodeOne(s, i) < 0) {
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
            utf8::append(out, unit);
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

bool isDigits(std::string_view s) {
    return !s.empty() &&
           std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

std::string lowerAscii(std::string s) {
    for (auto& c : s) {
        if (c >= 'A' && c <= 'Z') {
            c = static_cast<char>(c - 'A' + 'a');
        }
    }
    return s;
}

namespace {

bool controlCharacter(int32_t cp) {
    return cp < 0x20 || cp == 0x7f || (cp >= 0x80 && cp < 0xa0);
}

// Appends s with control characters and invalid bytes as \xNN (and, with `hideFormatting`,
// invisible formatting as \uNNNN), at most maxChars characters.
void appendEscaped(std::string& out, std::string_view s, size_t maxChars, bool keepTabs,
                   bool hideFormatting = false) {
    size_t chars = 0;
    for (size_t i = 0; i < s.size(); ++chars) {
        if (chars == maxChars) {
            out += "…";
            return;
        }
        size_t next = i;
        const int32_t cp = utf8::decodeOne(s, next);
        if (hideFormatting && cp >= 0 && invisibleFormatting(cp)) {
            char hex[12];
            std::snprintf(hex, sizeof hex, "\\u%04x", static_cast<unsigned>(cp));
            out += hex;
            i = next;
            continue;
        }
        if (controlCharacter(cp) && !(keepTabs && cp == '\t')) {
            // invalid bytes (-1) one at a time, control characters as their bytes
            const size_t end = cp < 0 ? i + 1 : next;
            for (; i < end; ++i) {
                char hex[8];
                std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned char>(s[i]));
                out += hex;
            }
            continue;
        }
        out.append(s.substr(i, next - i));
        i = next;
    }
}

}  // namespace

std::string echoed(std::string_view s, size_t maxChars) {
    std::string out = "'";
    appendEscaped(out, s, maxChars, false);
    return out + "'";
}

std::string oneLine(std::string_view message, size_t maxChars) {
    std::string out;
    appendEscaped(out, message, maxChars, false, true);
    return out;
}

bool invisibleFormatting(int32_t cp) {
    return (cp >= 0x202a && cp <= 0x202e) || (cp >= 0x2066 && cp <= 0x2069) || cp == 0x200e ||
           cp == 0x200f || cp == 0x061c || (cp >= 0x200b && cp <= 0x200d) || cp == 0x2060 ||
           cp == 0xfeff;
}

std::string cleanedForShow(std::string_view text) {
    std::string out;
    for (size_t i = 0; i < text.size();) {
        size_t next = i;
        const int32_t cp = utf8::decodeOne(text, next);
        if (cp < 0) {
            ++i;
            continue;
        }
        if (!controlCharacter(cp) && !invisibleFormatting(cp)) {
            out.append(text.substr(i, next - i));
        }
        i = next;
    }
    return out;
}

std::string printable(std::string_view message, size_t maxLineChars) {
    std::string out;
    size_t start = 0;
    while (true) {
        const size_t end = message.find('\n', start);
        appendEscaped(out, message.substr(start, end == std::string_view::npos ? end : end - start),
                      maxLineChars, true);
        if (end == std::string_view::npos) {
            return out;
        }
        out += '\n';
        start = end + 1;
    }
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

std::vector<Setting> settingLines(std::string_view content, const std::string& source) {
    std::vector<Setting> settings;
    for (const auto& line : statementLines(content)) {
        const auto fields = splitFields(line.text);
        if (fields.size() != 2) {
            throw InputError(source, line.number, "expected 'KEY VALUE'");
        }
        settings.push_back({line.number, std::string(fields[0]), std::string(fields[1])});
    }
    return settings;
}

int wholeNumberSetting(const Setting& setting, int low, int high, const std::string& source) {
    const auto v = parseDecimal(setting.value);
    if (!v || *v < low || *v > high || *v != static_cast<int>(*v)) {
        throw InputError(source, setting.line,
                         setting.key + ": expected a whole number from " + std::to_string(low) +
                             " to " + std::to_string(high) + ", found '" + setting.value + "'");
    }
    return static_cast<int>(*v);
}

double decimalSetting(const Setting& setting, double low, double high, const std::string& source) {
    const auto v = parseDecimal(setting.value);
    if (!v || *v < low || *v > high) {
        throw InputError(source, setting.line,
                         setting.key + ": expected a number from " + formatMs(low) + " to " +
                             formatMs(high) + ", found '" + setting.value + "'");
    }
    return *v;
}

}  // namespace rosto::core::text
