#pragma once

// The keys the kiosk knows, as the product names them: a terminal's PIN pad (digits, Enter,
// Backspace, Escape), an ATM's side keys F1-F8, and the attendant's own keys. The display
// translates the hardware's keys into these; everything above it sees only these.

#include <optional>
#include <string_view>

namespace rosto::ui {

enum class Key {
    Digit0,
    Digit1,
    Digit2,
    Digit3,
    Digit4,
    Digit5,
    Digit6,
    Digit7,
    Digit8,
    Digit9,
    F1,
    F2,
    F3,
    F4,
    F5,
    F6,
    F7,
    F8,
    Enter,
    Backspace,
    Escape,
    Repeat,            // * or R
    VolumeUp,          // +
    VolumeDown,        // -
    LipReading,        // # or L; with spoken navigation on, the privacy curtain
    SpokenNavigation,  // / on a numeric keypad, or F9: everything on the screen also said
    Help,              // . on a numeric keypad, or F10: the keys explained, aloud
};

inline constexpr int kSideKeys = 8;

// "0".."9", "F1".."F8", "Enter", "Backspace", "Escape", "Repeat", "VolumeUp", "VolumeDown",
// "LipReading", "SpokenNavigation", "Help": for logs, tests and the demo's scripts.
std::string_view nameOf(Key key);
std::optional<Key> keyNamed(std::string_view name);

Key digitKey(int digit);  // 0..9
Key sideKey(int index);   // 0..7: F1..F8
// The digit a key types, or the side key's index, if it is one.
std::optional<int> digitOf(Key key);
std::optional<int> sideKeyIndex(Key key);

}  // namespace rosto::ui
