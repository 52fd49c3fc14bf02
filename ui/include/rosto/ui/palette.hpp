#pragma once

// The kiosk's colours, and every pair of text and background they make, so that a test holds
// each pair to WCAG 2.2's contrast minimum for text (4.5:1).

#include <array>
#include <cstdint>

#include "rosto/core/colour.hpp"

namespace rosto::ui {

using Colour = core::Rgb;

namespace palette {
inline constexpr Colour kBackdrop{0xE6, 0xE8, 0xE4};
inline constexpr Colour kCaptionBand{0x1E, 0x24, 0x33};
inline constexpr Colour kCaptionText{0xFF, 0xFF, 0xFF};
inline constexpr Colour kHighlight{0xFF, 0xD2, 0x4A};  // the word being spoken, an option's key
inline constexpr Colour kHighlightText{0x1E, 0x24, 0x33};
inline constexpr Colour kButton{0x1D, 0x5A, 0xA8};
inline constexpr Colour kButtonText{0xFF, 0xFF, 0xFF};
inline constexpr Colour kEntry{0xFF, 0xFF, 0xFF};
inline constexpr Colour kEntryText{0x10, 0x10, 0x10};
inline constexpr Colour kEntryToCome{0x5F, 0x63, 0x6B};  // the places still to be typed
inline constexpr Colour kNoticeText{0x1E, 0x24, 0x33};   // on the backdrop
// A PIN pad's keys: light keys with dark characters, and the command keys in the colours the
// pads give them (ADA 2010 §707.6, ECBS): Corrigir yellow, Cancelar red, Confirmar green.
inline constexpr Colour kKey{0xFF, 0xFF, 0xFF};
inline constexpr Colour kKeyText{0x1E, 0x24, 0x33};
inline constexpr Colour kKeyEdge{0x5A, 0x62, 0x70};  // 3:1 at least against the backdrop
inline constexpr Colour kCorrect{0xF2, 0xC2, 0x30};
inline constexpr Colour kCorrectText{0x1E, 0x24, 0x33};
inline constexpr Colour kCancel{0xC0, 0x25, 0x25};
inline constexpr Colour kCancelText{0xFF, 0xFF, 0xFF};
inline constexpr Colour kConfirm{0x1B, 0x73, 0x30};
inline constexpr Colour kConfirmText{0xFF, 0xFF, 0xFF};
inline constexpr Colour kPressed{0x1E, 0x24, 0x33};  // any key or button under the finger
inline constexpr Colour kPressedText{0xFF, 0xFF, 0xFF};
inline constexpr Colour kDisabled{0xD0, 0xD3, 0xCE};  // a key the answer cannot take now
inline constexpr Colour kDisabledText{0x4A, 0x4F, 0x57};
inline constexpr Colour kTouchMark{0xC0, 0x25, 0x25};  // where the demo's finger touched
inline constexpr Colour kCurtain{0x00, 0x00, 0x00};    // the privacy curtain
inline constexpr Colour kCurtainText{0xB0, 0xB0, 0xB0};

struct TextPair {
    const char* what;
    Colour text, background;
};
inline constexpr std::array<TextPair, 14> kTextPairs{{
    {"caption", kCaptionText, kCaptionBand},
    {"word being spoken", kHighlightText, kHighlight},
    {"button label", kButtonText, kButton},
    {"option's key on a button", kHighlightText, kHighlight},
    {"entry field", kEntryText, kEntry},
    {"entry places to come", kEntryToCome, kEntry},
    {"notice", kNoticeText, kBackdrop},
    {"key", kKeyText, kKey},
    {"Corrigir", kCorrectText, kCorrect},
    {"Cancelar", kCancelText, kCancel},
    {"Confirmar", kConfirmText, kConfirm},
    {"pressed key", kPressedText, kPressed},
    {"key not available", kDisabledText, kDisabled},
    {"privacy curtain", kCurtainText, kCurtain},
}};
// Edges that show where a control is (WCAG 2.2 §1.4.11: 3:1 against what is beside them).
inline constexpr std::array<TextPair, 2> kEdgePairs{{
    {"key's edge", kKeyEdge, kBackdrop},
    {"button on the backdrop", kButton, kBackdrop},
}};
}  // namespace palette

using core::contrastRatio;

}  // namespace rosto::ui
