// The built-in presenter's mouth: lip contours as functions across the mouth, the inside (cavity,
// tongue, teeth) and the lips, for a posture; and the geometry the anchors and mask come from.

#include <algorithm>
#include <cmath>

#include "face_drawing.hpp"
#include "paint.hpp"
#include "rosto/presenter/mouth_geometry.hpp"

namespace rosto::presenter {

namespace {

using namespace paint;

constexpr double kMouthHalfWidth = 64;  // px at rest
constexpr double kAperture = 44;        // lip opening of [a], px
constexpr double kJawDrop = 24;         // chin travel of [a], px (the collar starts 20 px below)
constexpr double kUpperLip = 12;        // lip heights at the centre, px
constexpr double kLowerLip = 15;

// Lip contours as functions of u in [-1, 1] across the mouth.
struct Lips {
    MouthGeometry g;
    double tU, tL, ap, openHalf, roundness, tuck;

    double line(double u) const { return g.cornerY + (g.lipLineY - g.cornerY) * (1 - u * u); }
    double envelope(double u) const {
        const double v = u * g.halfWidth / openHalf;
        return std::abs(v) >= 1 ? 0 : std::pow(1 - v * v, 0.55 + 0.5 * roundness);
    }
    double bow(double u) const {
        const double a = std::abs(u);
        return std::pow(1 - u * u, 0.6) * (1 + 0.22 * std::exp(-std::pow((a - 0.3) / 0.15, 2)) -
                                           0.12 * std::exp(-std::pow(u / 0.1, 2)));
    }
    // The opening lifts the whole upper lip, so it keeps its height (lifting only its inner edge
    // would thin it to nothing at the centre of a wide [a], teeth against the skin).
    double upperInner(double u) const { return line(u) - 0.25 * ap * envelope(u); }
    double upperOuter(double u) const { return upperInner(u) - tU * bow(u); }
    double lowerInner(double u) const { return line(u) + 0.75 * ap * envelope(u); }
    double lowerOuter(double u) const {
        return lowerInner(u) + tL * std::pow(1 - u * u, 0.5) * (1 - 0.35 * tuck);
    }
    double x(double u) const { return g.centreX + u * g.halfWidth; }
};

Lips lipsOf(const Posture& p) {
    Lips l;
    l.g = mouthGeometry(p);
    l.tU = kUpperLip * (1 + 0.3 * p.round);
    l.tL = kLowerLip * (1 + 0.25 * p.round);
    l.ap = kAperture * p.aperture;
    l.openHalf = l.g.halfWidth * (0.90 - 0.35 * p.round);
    l.roundness = p.round;
    l.tuck = p.tuck;
    return l;
}

template <typename Top, typename Bottom>
void bandPath(cairo_t* cr, const Lips& l, Top top, Bottom bottom, double from = -1, double to = 1) {
    constexpr int kSteps = 64;
    cairo_new_path(cr);
    for (int i = 0; i <= kSteps; ++i) {
        const double u = from + (to - from) * i / kSteps;
        (i == 0 ? cairo_move_to : cairo_line_to)(cr, l.x(u), top(u));
    }
    for (int i = kSteps; i >= 0; --i) {
        const double u = from + (to - from) * i / kSteps;
        cairo_line_to(cr, l.x(u), bottom(u));
    }
    cairo_close_path(cr);
}

// The inside of an open mouth: the cavity, the tongue (its tip raised for [t d n l]) and the
// lower teeth, clipped to the opening.
void drawInside(cairo_t* cr, const Lips& l, const Posture& p, double opening) {
    const MouthGeometry& g = l.g;
    const double cx = g.centreX;
    const auto upperInner = [&](double u) { return l.upperInner(u); };
    const auto lowerInner = [&](double u) { return l.lowerInner(u); };
    bandPath(cr, l, upperInner, lowerInner);
    fillRadial(
        cr, cx, (g.upperInnerY + g.lowerInnerY) / 2, 1, g.halfWidth,
        {{0, {0.07, 0.02, 0.03}, 1}, {0.6, {0.20, 0.06, 0.07}, 1}, {1, {0.35, 0.12, 0.12}, 1}});
    cairo_save(cr);
    cairo_clip(cr);
    // tongue: its body low in the mouth, its tip raised towards the teeth for [t d n l]
    const double tongueTop = g.lowerInnerY - opening * (0.25 + 0.6 * p.tip);
    cairo_new_path(cr);
    cairo_save(cr);
    cairo_translate(cr, cx, g.lowerInnerY + opening * 0.15);
    cairo_scale(cr, l.openHalf * 0.8, std::max(1.0, g.lowerInnerY + opening * 0.15 - tongueTop));
    cairo_arc(cr, 0, 0, 1, kPi, 2 * kPi);
    cairo_restore(cr);
    cairo_close_path(cr);
    fillRadial(
        cr, cx, tongueTop + opening * 0.2, 1, l.openHalf,
        {{0, {0.80, 0.42, 0.44}, 1}, {0.6, {0.62, 0.27, 0.30}, 1}, {1, {0.40, 0.14, 0.16}, 1}}, 0,
        -3);
    cairo_new_path(cr);
    // lower teeth
    if (p.lower > 0) {
        const double h = 9 * p.lower;
        bandPath(
            cr, l, [&](double u) { return l.lowerInner(u) - h * (1 - u * u * 0.6); }, lowerInner,
            -0.6, 0.6);
        fillLinear(cr, 0, g.lowerInnerY - h, 0, g.lowerInnerY,
                   {{0, {0.86, 0.84, 0.80}, 1}, {1, {0.66, 0.62, 0.58}, 1}});
        cairo_new_path(cr);
    }
    cairo_restore(cr);
}

// The lips: a faint wider pass first so the vermilion border is soft, then the lips and their
// highlights.
void drawLips(cairo_t* cr, const Lips& l) {
    const MouthGeometry& g = l.g;
    const double cx = g.centreX;
    const auto upperInner = [&](double u) { return l.upperInner(u); };
    const auto lowerInner = [&](double u) { return l.lowerInner(u); };
    const auto upperOuter = [&](double u) { return l.upperOuter(u); };
    const auto lowerOuter = [&](double u) { return l.lowerOuter(u); };
    const Rgb lipUpper{0.66, 0.36, 0.35};
    const Rgb lipLower{0.76, 0.45, 0.43};
    bandPath(cr, l, upperOuter, upperInner);
    cairo_set_source_rgba(cr, lipUpper.r, lipUpper.g, lipUpper.b, 0.35);
    cairo_set_line_width(cr, 2.2);
    cairo_stroke_preserve(cr);
    fillLinear(cr, 0, g.upperOuterY, 0, g.lipLineY,
               {{0, {0.70, 0.40, 0.38}, 1}, {1, {0.55, 0.28, 0.28}, 1}});
    cairo_new_path(cr);
    bandPath(cr, l, lowerInner, lowerOuter);
    cairo_set_source_rgba(cr, lipLower.r, lipLower.g, lipLower.b, 0.35);
    cairo_set_line_width(cr, 2.2);
    cairo_stroke_preserve(cr);
    fillLinear(cr, 0, g.lowerInnerY, 0, g.lowerOuterY,
               {{0, {0.62, 0.31, 0.31}, 1}, {0.45, lipLower, 1}, {1, {0.70, 0.41, 0.39}, 1}});
    cairo_new_path(cr);
    softSpot(cr, cx - 6, g.lowerInnerY + 0.42 * (g.lowerOuterY - g.lowerInnerY), g.halfWidth * 0.34,
             4, {1, 0.92, 0.9}, 0.32);
    softSpot(cr, cx - 12, g.upperOuterY + 4, g.halfWidth * 0.22, 2.2, {1, 0.9, 0.88}, 0.18);
}

// The upper teeth, drawn over the lower lip when it is tucked under them ([f v]).
void drawUpperTeeth(cairo_t* cr, const Lips& l, const Posture& p) {
    const MouthGeometry& g = l.g;
    const double cx = g.centreX;
    const auto upperInner = [&](double u) { return l.upperInner(u); };
    const auto lowerInner = [&](double u) { return l.lowerInner(u); };
    const auto lowerOuter = [&](double u) { return l.lowerOuter(u); };
    const double h = 12 * p.upper + (p.tuck > 0 ? 4 : 0);
    cairo_save(cr);
    if (p.tuck <= 0) {
        bandPath(cr, l, upperInner, lowerInner);
        cairo_clip(cr);
    } else {
        bandPath(cr, l, upperInner, lowerOuter);
        cairo_clip(cr);
    }
    bandPath(
        cr, l, upperInner, [&](double u) { return l.upperInner(u) + h * (1 - u * u * 0.5); }, -0.72,
        0.72);
    fillLinear(
        cr, 0, g.upperInnerY, 0, g.upperInnerY + h,
        {{0, {0.82, 0.80, 0.76}, 1}, {0.3, {0.96, 0.94, 0.90}, 1}, {1, {0.84, 0.81, 0.76}, 1}});
    cairo_new_path(cr);
    for (int k = -2; k <= 2; ++k) {
        const double x = cx + k * 11 + (k > 0 ? 3 : k < 0 ? -3 : 0);
        if (k == 0) {
            continue;
        }
        cairo_move_to(cr, x, g.upperInnerY);
        cairo_line_to(cr, x, g.upperInnerY + h);
    }
    cairo_move_to(cr, cx, g.upperInnerY);
    cairo_line_to(cr, cx, g.upperInnerY + h);
    cairo_set_source_rgba(cr, 0.45, 0.38, 0.34, 0.25);
    cairo_set_line_width(cr, 0.9);
    cairo_stroke(cr);
    cairo_restore(cr);
}

// Where the lips meet (a closed mouth), and the corners.
void drawLipMeeting(cairo_t* cr, const Lips& l, double opening) {
    const MouthGeometry& g = l.g;
    const double cx = g.centreX;
    if (opening <= 0.5) {
        constexpr int kSteps = 48;
        cairo_new_path(cr);
        for (int i = 0; i <= kSteps; ++i) {
            const double u = -1 + 2.0 * i / kSteps;
            (i == 0 ? cairo_move_to : cairo_line_to)(cr, l.x(u), l.line(u));
        }
        cairo_set_source_rgba(cr, 0.30, 0.12, 0.12, 0.6);
        cairo_set_line_width(cr, 1.3);
        cairo_stroke(cr);
    }
    for (const double side : {-1.0, 1.0}) {
        softSpot(cr, cx + side * g.halfWidth, g.cornerY, 8, 5.5, {0.35, 0.17, 0.16}, 0.45);
    }
}

}  // namespace

void drawMouth(cairo_t* cr, const Posture& p) {
    const Lips l = lipsOf(p);
    const MouthGeometry& g = l.g;
    const double cx = g.centreX;
    // shadows around the mouth: below the lower lip, the chin's roundness
    softSpot(cr, cx, g.lowerOuterY + 12, g.halfWidth * 0.7, 9, kSkinDeep, 0.24);
    softSpot(cr, cx - 4, g.chinY - 32, 40, 24, kSkinLight, 0.2);
    softSpot(cr, cx, g.upperOuterY - 4, g.halfWidth * 0.9, 6, kSkinShade, 0.12);
    const double opening = g.lowerInnerY - g.upperInnerY;
    if (opening > 0.5) {
        drawInside(cr, l, p, opening);
    }
    drawLips(cr, l);
    if (p.upper > 0 && (opening > 0.5 || p.tuck > 0)) {
        drawUpperTeeth(cr, l, p);
    }
    drawLipMeeting(cr, l, opening);
}

void fillOpening(cairo_t* cr, const Posture& posture) {
    const Lips l = lipsOf(posture);
    if (l.g.lowerInnerY - l.g.upperInnerY <= 0.5) {
        return;  // closed: drawMouth draws no inside either
    }
    bandPath(
        cr, l, [&](double u) { return l.upperInner(u); },
        [&](double u) { return l.lowerInner(u); });
    cairo_fill(cr);
}

synth::Point2 innerLipPoint(const Posture& posture, double u, bool upper) {
    const Lips l = lipsOf(posture);
    return {l.x(u), upper ? l.upperInner(u) : l.lowerInner(u)};
}

synth::Point2 outerLipPoint(const Posture& posture, double u, bool upper) {
    const Lips l = lipsOf(posture);
    return {l.x(u), upper ? l.upperOuter(u) : l.lowerOuter(u)};
}

MouthGeometry mouthGeometry(const Posture& p) {
    MouthGeometry g;
    g.centreX = kCentreX;
    g.lipLineY = kLipLineY;
    // Proportions of an adult face about 140 mm wide drawn 400 px wide (2.9 px/mm).
    g.halfWidth = kMouthHalfWidth * p.width;
    g.jawDrop = kJawDrop * p.jaw;
    g.cornerY = kLipLineY + 4 * p.jaw;
    g.chinY = kChinY + g.jawDrop;
    const double tU = kUpperLip * (1 + 0.3 * p.round);
    const double tL = kLowerLip * (1 + 0.25 * p.round);
    const double ap = kAperture * p.aperture;
    const double bow0 = 1 + 0.22 * std::exp(-4.0) - 0.12;  // the cupid's bow at the centre
    g.upperInnerY = kLipLineY - 0.25 * ap;
    g.lowerInnerY = kLipLineY + 0.75 * ap;
    g.upperOuterY = g.upperInnerY - tU * bow0;
    g.lowerOuterY = g.lowerInnerY + tL * (1 - 0.35 * p.tuck);
    return g;
}

}  // namespace rosto::presenter
