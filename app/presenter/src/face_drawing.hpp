#pragma once

// The drawing of the built-in presenter, in the coordinates of its 600x800 design.

#include <cairo.h>

#include "rosto/presenter/postures.hpp"

namespace rosto::presenter {

inline constexpr double kDesignWidth = 600;
inline constexpr double kDesignHeight = 800;
inline constexpr double kCentreX = 300;

// The whole face for `posture`, eyes open or closed.
void drawFace(cairo_t* cr, const Posture& posture, bool eyesClosed);

// y of the (jaw-deformed) face outline at x, on the lower right segment or its mirror.
double jawOutlineY(double x, double jawDrop);

}  // namespace rosto::presenter
