#include "rosto/core/colour.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rosto::core {

std::optional<Rgb> parseHexColour(std::string_view text) {
    if (text.size() != 7 || text[0] != '#') {
        return std::nullopt;
    }
    uint8_t v[3] = {0, 0, 0};
    for (size_t i = 0; i < 6; ++i) {
        const char c = text[1 + i];
        const int digit = c >= '0' && c <= '9'   ? c - '0'
                          : c >= 'a' && c <= 'f' ? c - 'a' + 10
                          : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                                 : -1;
        if (digit < 0) {
            return std::nullopt;
        }
        v[i / 2] = static_cast<uint8_t>(v[i / 2] * 16 + digit);
    }
    return Rgb{v[0], v[1], v[2]};
}

std::string hexOf(Rgb c) {
    char s[8];
    std::snprintf(s, sizeof s, "#%02X%02X%02X", c.r, c.g, c.b);
    return s;
}

double contrastRatio(Rgb a, Rgb b) {
    const auto luminance = [](Rgb c) {
        const auto linear = [](uint8_t v) {
            const double s = v / 255.0;
            return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
        };
        return 0.2126 * linear(c.r) + 0.7152 * linear(c.g) + 0.0722 * linear(c.b);
    };
    const double la = luminance(a);
    const double lb = luminance(b);
    return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

}  // namespace rosto::core
