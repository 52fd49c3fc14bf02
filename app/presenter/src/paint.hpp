#pragma once

// Cairo painting as the presenter is drawn: soft gradients and spots of colour, the skin's
// palette under its key light, and the deterministic randomness of hairs. Shared by the face's
// drawing and the mouth's.

#include <cairo.h>

#include <algorithm>
#include <cstdint>
#include <initializer_list>

namespace rosto::presenter::paint {

inline constexpr double kPi = 3.14159265358979323846;

struct Rgb {
    double r, g, b;
};

// Skin and other colours of the presenter, under a key light from the upper left.
inline constexpr Rgb kSkinLight{0.93, 0.77, 0.65};
inline constexpr Rgb kSkin{0.86, 0.66, 0.54};
inline constexpr Rgb kSkinShade{0.68, 0.47, 0.38};
inline constexpr Rgb kSkinDeep{0.52, 0.34, 0.28};
inline constexpr Rgb kHair{0.16, 0.10, 0.07};
inline constexpr Rgb kHairLight{0.33, 0.22, 0.15};

struct Stop {
    double at;
    Rgb c;
    double a;
};

void fillRadial(cairo_t* cr, double x, double y, double r0, double r1,
                std::initializer_list<Stop> stops, double fx = 0, double fy = 0);
void fillLinear(cairo_t* cr, double x0, double y0, double x1, double y1,
                std::initializer_list<Stop> stops);
// A soft elliptical spot of colour fading to nothing: shading without edges.
void softSpot(cairo_t* cr, double x, double y, double rx, double ry, Rgb c, double alpha);

// Deterministic pseudo-random numbers for hair strands and brow hairs.
struct Lcg {
    uint32_t state;
    double next() {
        state = state * 1664525u + 1013904223u;
        return static_cast<double>(state >> 8) / 16777216.0;
    }
};

inline double smoothstep(double e) {
    e = std::clamp(e, 0.0, 1.0);
    return e * e * (3 - 2 * e);
}

}  // namespace rosto::presenter::paint
