#include "rosto/ui/keys.hpp"

#include <array>
#include <stdexcept>

namespace rosto::ui {

namespace {

constexpr std::array<std::string_view, 27> kNames = {"0",          "1",
                                                     "2",          "3",
                                                     "4",          "5",
                                                     "6",          "7",
                                                     "8",          "9",
                                                     "F1",         "F2",
                                                     "F3",         "F4",
                                                     "F5",         "F6",
                                                     "F7",         "F8",
                                                     "Enter",      "Backspace",
                                                     "Escape",     "Repeat",
                                                     "VolumeUp",   "VolumeDown",
                                                     "LipReading", "SpokenNavigation",
                                                     "Help"};

static_assert(kNames.size() == static_cast<size_t>(Key::Help) + 1);

}  // namespace

std::string_view nameOf(Key key) {
    return kNames[static_cast<size_t>(key)];
}

std::optional<Key> keyNamed(std::string_view name) {
    for (size_t i = 0; i < kNames.size(); ++i) {
        if (kNames[i] == name) {
            return static_cast<Key>(i);
        }
    }
    return std::nullopt;
}

Key digitKey(int digit) {
    if (digit < 0 || digit > 9) {
        throw std::invalid_argument("digitKey: " + std::to_string(digit) + " is not a digit");
    }
    return static_cast<Key>(static_cast<int>(Key::Digit0) + digit);
}

Key sideKey(int index) {
    if (index < 0 || index >= kSideKeys) {
        throw std::invalid_argument("sideKey: no side key " + std::to_string(index));
    }
    return static_cast<Key>(static_cast<int>(Key::F1) + index);
}

std::optional<int> digitOf(Key key) {
    if (key >= Key::Digit0 && key <= Key::Digit9) {
        return static_cast<int>(key) - static_cast<int>(Key::Digit0);
    }
    return std::nullopt;
}

std::optional<int> sideKeyIndex(Key key) {
    if (key >= Key::F1 && key <= Key::F8) {
        return static_cast<int>(key) - static_cast<int>(Key::F1);
    }
    return std::nullopt;
}

}  // namespace rosto::ui
