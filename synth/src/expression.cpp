#include "rosto/synth/expression.hpp"

#include <algorithm>
#include <cmath>

#include "rosto/synth/renderer.hpp"
#include "row_warp.hpp"

namespace rosto::synth {

namespace {

// One handle of the displacement: points near `centre` move by `by`, fading as a Gaussian of
// width `sigma`.
struct Handle {
    Point2 centre;
    Point2 by;
    double sigma = 1;
};

// The eyes' centres within a base's eye region (brows and eyes, cut with a margin): measured on
// the built-in presenter (0.24 / 0.76 of the width, 0.61 of the height) and on the photo
// builder's region (about 0.29 / 0.71): between the two.
constexpr double kEyeAcross = 0.265, kEyeDown = 0.6;

std::vector<Handle> handlesOf(const Expression& given, const FaceFeatures& f) {
    std::vector<Handle> h;
    const double u = f.unit;
    if (!(u > 0) || !std::isfinite(u)) {
        return h;
    }
    // weights outside 0..1 (or not numbers) would move the face past any sense
    const auto weight = [](double v) { return std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.0; };
    const Expression e{weight(given.smile), weight(given.attentive), weight(given.concern),
                       weight(given.mouth)};
    // a rounded mouth widens less: its corners go up more than out
    const double width =
        std::hypot(f.leftCorner.x - f.rightCorner.x, f.leftCorner.y - f.rightCorner.y);
    const double rest = f.restMouthWidth > 0 ? f.restMouthWidth : width;
    const double spread = std::clamp(width * width / (rest * rest), 0.3, 1.0);
    for (const auto& [corner, out] :
         {std::pair{f.rightCorner, -1.0}, std::pair{f.leftCorner, 1.0}}) {
        const double smile = e.smile * e.mouth, pressed = e.concern * e.mouth;
        h.push_back(
            {corner, {smile * out * f.smile.out * u * spread, -smile * f.smile.up * u}, 0.22 * u});
        h.push_back({corner, {-pressed * out * 0.012 * u, pressed * 0.016 * u}, 0.2 * u});
    }
    if (f.eyes) {
        for (const auto& [eye, out] :
             {std::pair{f.eyes->first, -1.0}, std::pair{f.eyes->second, 1.0}}) {
            // the cheeks rise with the corners
            h.push_back({{eye.x + out * 0.1 * u, eye.y + 0.62 * u},
                         {0, -e.smile * 0.035 * (f.smile.up / SmileShape{}.up) * u},
                         0.26 * u});
            h.push_back({{eye.x, eye.y + 0.14 * u}, {0, -e.smile * f.smile.lids * u}, 0.09 * u});
            h.push_back({{eye.x, eye.y - 0.32 * u}, {0, -e.attentive * 0.045 * u}, 0.2 * u});
            h.push_back({{eye.x, eye.y - 0.13 * u}, {0, -e.attentive * 0.01 * u}, 0.08 * u});
            // concern: the inner brows up and drawn a little together
            h.push_back({{eye.x - out * 0.14 * u, eye.y - 0.3 * u},
                         {-out * e.concern * 0.02 * u, -e.concern * 0.06 * u},
                         0.12 * u});
        }
    }
    std::erase_if(h, [](const Handle& k) { return k.by.x == 0 && k.by.y == 0; });
    return h;
}

Point2 displacementAt(const std::vector<Handle>& handles, Point2 p) {
    Point2 d{0, 0};
    for (const Handle& k : handles) {
        const double dx = p.x - k.centre.x, dy = p.y - k.centre.y;
        const double w = std::exp(-(dx * dx + dy * dy) / (2 * k.sigma * k.sigma));
        d.x += w * k.by.x;
        d.y += w * k.by.y;
    }
    return d;
}

}  // namespace

FaceFeatures featuresOf(const ImageBase& base, const std::vector<Point2>& anchors) {
    FaceFeatures f;
    const auto p3 = base.anchorIndex("P3"), p4 = base.anchorIndex("P4");
    if (!p3 || !p4 || base.mouths.empty()) {
        return f;
    }
    const MouthImage& rest = base.mouths.front();  // the canonical rest viseme
    const std::vector<Point2>& at = anchors.size() > std::max(*p3, *p4) ? anchors : rest.anchors;
    if (at.size() <= std::max(*p3, *p4) || rest.anchors.size() <= std::max(*p3, *p4)) {
        return f;
    }
    const Point2 crop{static_cast<double>(base.cropX), static_cast<double>(base.cropY)};
    f.rightCorner = {crop.x + at[*p3].x, crop.y + at[*p3].y};
    f.leftCorner = {crop.x + at[*p4].x, crop.y + at[*p4].y};
    f.restMouthWidth = std::hypot(rest.anchors[*p4].x - rest.anchors[*p3].x,
                                  rest.anchors[*p4].y - rest.anchors[*p3].y);
    f.smile = base.smile.value_or(SmileShape{});
    if (!base.eyesClosed.pixels.empty()) {
        const double w = base.eyesClosed.width, h = base.eyesClosed.height;
        const double y = base.eyesY + kEyeDown * h;
        f.eyes = std::pair{Point2{base.eyesX + kEyeAcross * w, y},
                           Point2{base.eyesX + (1 - kEyeAcross) * w, y}};
        f.unit = (1 - 2 * kEyeAcross) * w;
    } else {
        f.unit = 1.3 * f.restMouthWidth;  // faces' eyes are about that far apart
    }
    return f;
}

Point2 expressed(const Expression& e, const FaceFeatures& f, Point2 p) {
    const Point2 d = displacementAt(handlesOf(e, f), p);
    return {p.x + d.x, p.y + d.y};
}

void applyExpression(const RgbaImage& frame, const Expression& e, const FaceFeatures& f,
                     RgbaImage& out) {
    if (out.width != frame.width || out.height != frame.height) {
        out = RgbaImage(frame.width, frame.height);
    }
    const std::vector<Handle> handles = handlesOf(e, f);
    out.pixels = frame.pixels;
    if (handles.empty()) {
        return;
    }
    // only what the handles reach (three widths) changes
    detail::RowWarp warp(frame);
    std::vector<Handle> near;
    for (int y = 0; y < frame.height; ++y) {
        near.clear();
        double left = frame.width, right = 0;
        for (const Handle& k : handles) {
            if (std::abs(y - k.centre.y) < 3 * k.sigma) {
                near.push_back(k);
                left = std::min(left, k.centre.x - 3 * k.sigma);
                right = std::max(right, k.centre.x + 3 * k.sigma);
            }
        }
        const int x0 = std::clamp(static_cast<int>(std::floor(left)), 0, frame.width);
        const int x1 = std::clamp(static_cast<int>(std::ceil(right)) + 1, x0, frame.width);
        if (near.empty() || x0 >= x1) {
            continue;
        }
        // sampled back through the displacement where it lands (first order: it is small and
        // smooth beside the sizes it moves)
        warp.row(
            y, x0, x1,
            [&](double x, double yy) {
                const Point2 d = displacementAt(near, {x, yy});
                return Point2{x - d.x, yy - d.y};
            },
            out);
    }
}

void ExpressionBlend::target(const Expression& e, double seconds) {
    if (e.smile == to_.smile && e.attentive == to_.attentive && e.concern == to_.concern) {
        return;  // a new screen of the same mood: the face goes on as it was
    }
    from_ = at(seconds);
    to_ = e;
    since_ = seconds;
}

Expression ExpressionBlend::at(double seconds) const {
    const double s = hermiteEase(std::clamp((seconds - since_) / kRampS, 0.0, 1.0));
    const auto mix = [s](double a, double b) { return a + (b - a) * s; };
    return {mix(from_.smile, to_.smile), mix(from_.attentive, to_.attentive),
            mix(from_.concern, to_.concern)};
}

}  // namespace rosto::synth
