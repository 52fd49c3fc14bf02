#include "rosto/synth/mask.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rosto::synth {

bool insideContour(const Contour& c, Point2 p) {
    bool inside = false;
    forEachCrossing(c, p.y, [&](double x) {
        if (p.x < x) {
            inside = !inside;
        }
    });
    return inside;
}

double distanceToContour(const Contour& c, Point2 p) {
    double best = std::numeric_limits<double>::infinity();
    for (size_t i = 0, j = c.size() - 1; i < c.size(); j = i++) {
        const double ex = c[i].x - c[j].x;
        const double ey = c[i].y - c[j].y;
        const double lengthSquared = ex * ex + ey * ey;
        double t =
            lengthSquared > 0 ? ((p.x - c[j].x) * ex + (p.y - c[j].y) * ey) / lengthSquared : 0;
        t = std::clamp(t, 0.0, 1.0);
        best = std::min(best, std::hypot(p.x - (c[j].x + t * ex), p.y - (c[j].y + t * ey)));
    }
    return best;
}

double maskAlpha(const Contour& inner, const Contour& outer, Point2 p) {
    if (insideContour(inner, p)) {
        return 1;
    }
    if (!insideContour(outer, p)) {
        return 0;
    }
    const double toOuter = distanceToContour(outer, p);
    const double toInner = distanceToContour(inner, p);
    return toOuter / (toOuter + toInner);
}

GreyImage buildMask(int width, int height, const Contour& inner, const Contour& outer) {
    GreyImage mask(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const double a =
                maskAlpha(inner, outer, {static_cast<double>(x), static_cast<double>(y)});
            mask.at(x, y) = static_cast<uint8_t>(std::lround(a * 255));
        }
    }
    return mask;
}

}  // namespace rosto::synth
