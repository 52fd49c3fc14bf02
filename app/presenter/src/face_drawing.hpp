#pragma once

// The drawing of the built-in presenter, in the coordinates of its 600x800 design.

#include <cairo.h>

#include "rosto/presenter/postures.hpp"
#include "rosto/synth/image.hpp"

namespace rosto::presenter {

inline constexpr double kDesignWidth = 600;
inline constexpr double kDesignHeight = 800;
inline constexpr double kCentreX = 300;
inline constexpr double kLipLineY = 535;  // where the lips meet at rest
inline constexpr double kChinY = 652;     // the chin's lowest point at rest
// The shirt collar's straight top edge, kCentreX ± kCollarHalfWidth at kCollarTopY: fixed on
// the body, which the jaw does not move.
inline constexpr double kCollarTopY = 684;
inline constexpr double kCollarHalfWidth = 50;
// The nostrils' centres, presenter's right then left; the nose does not move with the mouth.
inline constexpr synth::Point2 kNostrils[2] = {{kCentreX - 29, 479}, {kCentreX + 29, 479}};

// The whole face for `posture`, eyes open or closed.
void drawFace(cairo_t* cr, const Posture& posture, bool eyesClosed);

// The mouth for `posture`: its inside (cavity, tongue, teeth), the lips, the corners
// (mouth_drawing.cpp).
void drawMouth(cairo_t* cr, const Posture& posture);

// Fills the mouth's opening for `posture` (between the inner lip contours) with the source.
void fillOpening(cairo_t* cr, const Posture& posture);

// y of the (jaw-deformed) face outline at x, on the lower right segment or its mirror.
double jawOutlineY(double x, double jawDrop);

}  // namespace rosto::presenter
