#pragma once

// The transparency mask of docs/system.md, from an inner contour CI (fully visible inside) and an
// outer contour CE (nothing visible outside):
//   α = 1 inside CI, 0 outside CE, dist(CE,p) / (dist(CE,p) + dist(CI,p)) in between.

#include <cstddef>
#include <vector>

#include "rosto/synth/image.hpp"

namespace rosto::synth {

using Contour = std::vector<Point2>;  // closed polygon, vertices in order, pixel coordinates

// α in [0, 1] at a point (pixel centres are at integer coordinates).
double maskAlpha(const Contour& inner, const Contour& outer, Point2 p);

// The mask as 8-bit grey (255 = α 1), rounded to nearest.
GreyImage buildMask(int width, int height, const Contour& inner, const Contour& outer);

// Calls f(x) for every edge of the closed polygon that the horizontal line at y crosses, with
// the x where it does: the crossings of the even-odd rule (insideContour counts those to the
// right of its point; a scanline fill takes them in pairs).
template <typename F>
void forEachCrossing(const Contour& c, double y, F&& f) {
    for (size_t i = 0, j = c.size() - 1; i < c.size(); j = i++) {
        const Point2 a = c[i];
        const Point2 b = c[j];
        if ((a.y > y) != (b.y > y)) {
            f((b.x - a.x) * (y - a.y) / (b.y - a.y) + a.x);
        }
    }
}

// Even-odd rule point-in-polygon test and the shortest distance to a closed polygon's edges.
bool insideContour(const Contour& c, Point2 p);
double distanceToContour(const Contour& c, Point2 p);

}  // namespace rosto::synth
