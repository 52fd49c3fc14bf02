#pragma once

// The hardware's keys as the product names them, and back (for simulated input).

#include <SDL.h>

#include <optional>

#include "rosto/ui/keys.hpp"

namespace rosto::ui {

// The product's key for a hardware key, nothing for keys it does not use.
std::optional<Key> keyOf(SDL_Keycode k);
// The hardware key simulated for a product key: the one a terminal's PIN pad sends.
SDL_Keycode keycodeOf(Key key);

}  // namespace rosto::ui
