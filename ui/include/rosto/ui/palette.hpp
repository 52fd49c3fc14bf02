#pragma once

// The kiosk's colours, and every pair of text and background they make, so that a test holds
// each pair to WCAG 2.2's contrast minimum for text (4.5:1).

#include <array>
#include <cstdint>

namespace rosto::ui {

struct Colour {
    uint8_t r = 0, g = 0, b = 0;
};

namespace palette {
inline constexpr Colour kBackdrop{0xE6, 0xE8, 0xE4};
inline constexpr Colour kCaptionBand{0x1E, 0x24, 0x33};
inline constexpr Colour kCaptionText{0xFF, 0xFF, 0xFF};
inline constexpr Colour kHighlight{0xFF, 0xD2, 0x4A};  // the word being spoken, the side keys
inline constexpr Colour kHighlightText{0x1E, 0x24, 0x33};
inline constexpr Colour kButton{0x1D, 0x5A, 0xA8};
inline constexpr Colour kButtonText{0xFF, 0xFF, 0xFF};
inline constexpr Colour kEntry{0xFF, 0xFF, 0xFF};
inline constexpr Colour kEntryText{0x10, 0x10, 0x10};

struct TextPair {
    const char* what;
    Colour text, background;
};
inline constexpr std::array<TextPair, 5> kTextPairs{{
    {"caption", kCaptionText, kCaptionBand},
    {"word being spoken", kHighlightText, kHighlight},
    {"button label", kButtonText, kButton},
    {"side key on a button", kHighlight, kButton},
    {"entry field", kEntryText, kEntry},
}};
}  // namespace palette

// WCAG 2.2's contrast ratio of two sRGB colours, 1 to 21.
double contrastRatio(Colour a, Colour b);

}  // namespace rosto::ui
