#pragma once

// sRGB colours as operators write them (#RRGGBB) and WCAG 2.2's contrast between two of them:
// the kiosk's palette and a script's brand colours are held to the same minimum.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace rosto::core {

struct Rgb {
    uint8_t r = 0, g = 0, b = 0;
    bool operator==(const Rgb&) const = default;
};

// "#1D5AA8" (either case); nullopt for anything else.
std::optional<Rgb> parseHexColour(std::string_view text);
std::string hexOf(Rgb c);

// WCAG 2.2's contrast ratio of two sRGB colours, 1 to 21.
double contrastRatio(Rgb a, Rgb b);

// Text needs 4.5:1 against its background (WCAG 2.2 §1.4.3); a control's edge 3:1 (§1.4.11).
inline constexpr double kTextContrast = 4.5;
inline constexpr double kEdgeContrast = 3.0;

}  // namespace rosto::core
