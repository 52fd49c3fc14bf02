#include "sdl_keys.hpp"

namespace rosto::ui {

std::optional<Key> keyOf(SDL_Keycode k) {
    if (k >= SDLK_0 && k <= SDLK_9) {
        return digitKey(static_cast<int>(k - SDLK_0));
    }
    if (k >= SDLK_KP_1 && k <= SDLK_KP_9) {
        return digitKey(static_cast<int>(k - SDLK_KP_1) + 1);
    }
    if (k >= SDLK_F1 && k <= SDLK_F8) {
        return sideKey(static_cast<int>(k - SDLK_F1));
    }
    switch (k) {
        case SDLK_KP_0:
            return Key::Digit0;
        case SDLK_RETURN:
        case SDLK_KP_ENTER:
            return Key::Enter;
        case SDLK_BACKSPACE:
            return Key::Backspace;
        case SDLK_ESCAPE:
            return Key::Escape;
        case SDLK_ASTERISK:
        case SDLK_KP_MULTIPLY:
            return Key::Repeat;
        case SDLK_PLUS:
        case SDLK_EQUALS:  // + without Shift on most layouts
        case SDLK_KP_PLUS:
            return Key::VolumeUp;
        case SDLK_MINUS:
        case SDLK_KP_MINUS:
            return Key::VolumeDown;
        case SDLK_HASH:
            return Key::LipReading;
        case SDLK_KP_DIVIDE:
        case SDLK_SLASH:
        case SDLK_F9:
            return Key::SpokenNavigation;
        case SDLK_KP_PERIOD:
        case SDLK_F10:
            return Key::Help;
        default:
            return std::nullopt;
    }
}

SDL_Keycode keycodeOf(Key key) {
    if (const auto d = digitOf(key)) {
        return SDLK_0 + *d;
    }
    if (const auto i = sideKeyIndex(key)) {
        return SDLK_F1 + *i;
    }
    switch (key) {
        case Key::Enter:
            return SDLK_RETURN;
        case Key::Backspace:
            return SDLK_BACKSPACE;
        case Key::Escape:
            return SDLK_ESCAPE;
        case Key::Repeat:
            return SDLK_KP_MULTIPLY;
        case Key::VolumeUp:
            return SDLK_KP_PLUS;
        case Key::VolumeDown:
            return SDLK_KP_MINUS;
        case Key::SpokenNavigation:
            return SDLK_KP_DIVIDE;
        case Key::Help:
            return SDLK_KP_PERIOD;
        default:
            return SDLK_HASH;  // Key::LipReading
    }
}

}  // namespace rosto::ui
