// The built-in presenter, drawn with Cairo: one function draws the whole face for a posture, so
// lighting and skin are the same in the base face and in every viseme, and the crops blend back
// without seams. No outlines and no flat fills: every surface is a gradient, every feature edge
// soft shading. Coordinates are those of the 600x800 design; callers scale the context.

#include "face_drawing.hpp"

#include "paint.hpp"

#include "rosto/presenter/presenter.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace rosto::presenter {

namespace {

using namespace paint;

// The jaw carries the chin down; the effect fades towards the cheeks and is nothing 100 px from
// the centre, inside the mask's opaque part, so that no posture changes a pixel the mask blends
// with the base face (Presenter.EveryPostureChangesTheFaceOnlyInsideTheMask).
synth::Point2 jawDeform(synth::Point2 p, double jawDrop) {
    const double below = kLipLineY + 7;  // the lower lip's root: nothing above it moves
    const double vertical = smoothstep((p.y - below) / (kChinY - below));
    const double dx = (p.x - kCentreX) / 100;
    const double horizontal = std::max(0.0, 1 - dx * dx);
    return {p.x, p.y + jawDrop * vertical * horizontal};
}

// A point of the cubic p0 c1 c2 p3 at t.
synth::Point2 cubicAt(synth::Point2 p0, synth::Point2 c1, synth::Point2 c2, synth::Point2 p3,
                      double t) {
    const double a = (1 - t) * (1 - t) * (1 - t), b = 3 * t * (1 - t) * (1 - t),
                 c = 3 * t * t * (1 - t), d = t * t * t;
    return {a * p0.x + b * c1.x + c * c2.x + d * p3.x, a * p0.y + b * c1.y + c * c2.y + d * p3.y};
}

// The face outline's right half, top to chin, as cubic segments; the left half is its mirror.
constexpr synth::Point2 kHeadRight[] = {{300, 112}, {395, 112},   {468, 190}, {470, 320},
                                        {474, 430}, {464, 510},   {436, 565}, {406, 620},
                                        {356, 650}, {300, kChinY}};

void headPath(cairo_t* cr, double jawDrop) {
    // The outline's points are deformed, not the curves' control points: a moved control point
    // would bend the whole segment up to the cheek, beyond the mask (a seam in the frame), and
    // the jaw anchors (jawOutlineY) are taken from the same deformed points.
    constexpr int kSteps = 48;
    std::vector<synth::Point2> right;
    for (int i = 0; i + 3 < 10; i += 3) {
        for (int k = i == 0 ? 0 : 1; k <= kSteps; ++k) {
            right.push_back(jawDeform(cubicAt(kHeadRight[i], kHeadRight[i + 1], kHeadRight[i + 2],
                                              kHeadRight[i + 3], static_cast<double>(k) / kSteps),
                                      jawDrop));
        }
    }
    cairo_new_path(cr);
    for (size_t k = 0; k < right.size(); ++k) {
        (k == 0 ? cairo_move_to : cairo_line_to)(cr, right[k].x, right[k].y);
    }
    for (size_t k = right.size() - 1; k-- > 1;) {
        cairo_line_to(cr, 600 - right[k].x, right[k].y);
    }
    cairo_close_path(cr);
}

void drawBackground(cairo_t* cr) {
    cairo_rectangle(cr, 0, 0, 600, 800);
    fillLinear(cr, 0, 0, 0, 800, {{0, {0.80, 0.84, 0.88}, 1}, {1, {0.56, 0.62, 0.69}, 1}});
    cairo_new_path(cr);
    softSpot(cr, 260, 300, 330, 330, {0.93, 0.95, 0.97}, 0.55);
}

void drawBody(cairo_t* cr) {
    // blazer
    cairo_new_path(cr);
    cairo_move_to(cr, -20, 800);
    cairo_curve_to(cr, -10, 730, 60, 706, 190, 690);
    cairo_curve_to(cr, 240, 684, 262, 700, 300, 766);
    cairo_curve_to(cr, 338, 700, 360, 684, 410, 690);
    cairo_curve_to(cr, 540, 706, 610, 730, 620, 800);
    cairo_close_path(cr);
    fillLinear(
        cr, 0, 680, 600, 800,
        {{0, {0.16, 0.20, 0.31}, 1}, {0.5, {0.11, 0.14, 0.23}, 1}, {1, {0.07, 0.09, 0.15}, 1}});
    cairo_new_path(cr);
    // shirt collar
    cairo_move_to(cr, 238, 698);
    cairo_curve_to(cr, 262, 708, 282, 736, 300, 776);
    cairo_curve_to(cr, 318, 736, 338, 708, 362, 698);
    cairo_line_to(cr, kCentreX + kCollarHalfWidth, kCollarTopY);
    cairo_line_to(cr, kCentreX - kCollarHalfWidth, kCollarTopY);
    cairo_close_path(cr);
    fillLinear(cr, 240, 680, 360, 760, {{0, {0.97, 0.97, 0.98}, 1}, {1, {0.80, 0.82, 0.86}, 1}});
    cairo_new_path(cr);
}

void neckPath(cairo_t* cr) {
    cairo_new_path(cr);
    cairo_move_to(cr, 212, 560);
    cairo_curve_to(cr, 214, 630, 206, 680, 196, 790);
    cairo_line_to(cr, 404, 790);
    cairo_curve_to(cr, 394, 680, 386, 630, 388, 560);
    cairo_close_path(cr);
}

void drawNeck(cairo_t* cr, double jawDrop) {
    // An adult's neck is nearly as wide as the jaw; a narrow one reads as a mannequin's.
    neckPath(cr);
    fillLinear(cr, 198, 0, 402, 0,
               {{0, kSkinDeep, 1}, {0.25, kSkinShade, 1}, {0.6, kSkin, 1}, {1, kSkinDeep, 1}});
    cairo_save(cr);
    neckPath(cr);
    cairo_clip(cr);
    // the key light is above: the jaw shades the neck's top
    cairo_rectangle(cr, 190, 600, 220, 140);
    fillLinear(cr, 0, 610, 0, 735,
               {{0, {0.30, 0.17, 0.14}, 0.75},
                {0.45, {0.34, 0.20, 0.17}, 0.45},
                {1, {0.34, 0.20, 0.17}, 0}});
    cairo_new_path(cr);
    cairo_restore(cr);
    // the collar's shadow on the neck, and the chin's
    softSpot(cr, 300, 700, 96, 14, {0.30, 0.20, 0.18}, 0.35);
    softSpot(cr, 300, kChinY + jawDrop + 6, 70, 20, {0.36, 0.22, 0.19}, 0.55);
}

void drawEars(cairo_t* cr) {
    // From the brow's height to the nose's base, as an ear is.
    for (const double side : {-1.0, 1.0}) {
        const double x = kCentreX + side * 170;
        cairo_new_path(cr);
        cairo_save(cr);
        cairo_translate(cr, x, 420);
        cairo_scale(cr, 24, 64);
        cairo_arc(cr, 0, 0, 1, 0, 2 * kPi);
        cairo_restore(cr);
        fillRadial(cr, x, 420, 2, 64, {{0, kSkin, 1}, {0.7, kSkinShade, 1}, {1, kSkinDeep, 1}},
                   -side * 8, -14);
        cairo_new_path(cr);
        softSpot(cr, x + side * 5, 418, 11, 38, kSkinDeep, 0.5);    // the bowl
        softSpot(cr, x + side * 12, 404, 5, 36, kSkinLight, 0.25);  // the rim catches the light
    }
}

void hairBackPath(cairo_t* cr) {
    cairo_new_path(cr);
    cairo_move_to(cr, 126, 640);
    cairo_curve_to(cr, 92, 560, 96, 500, 100, 440);
    cairo_curve_to(cr, 74, 250, 160, 58, 300, 56);
    cairo_curve_to(cr, 440, 58, 526, 250, 500, 440);
    cairo_curve_to(cr, 504, 500, 508, 560, 474, 640);
    cairo_curve_to(cr, 430, 600, 170, 600, 126, 640);  // behind the face, not under the chin
    cairo_close_path(cr);
}

void drawHairBack(cairo_t* cr) {
    hairBackPath(cr);
    fillRadial(cr, 270, 190, 20, 320,
               {{0, kHairLight, 1}, {0.5, kHair, 1}, {1, {0.07, 0.04, 0.03}, 1}}, -30, -40);
    // Hair has volume, not a surface: strands run down along the head's round, and at the edge
    // some stray a little past the outline, which is never one clean curve.
    constexpr synth::Point2 kOutline[4][4] = {{{300, 56}, {160, 58}, {74, 250}, {100, 440}},
                                              {{300, 56}, {440, 58}, {526, 250}, {500, 440}},
                                              {{100, 440}, {96, 500}, {92, 560}, {126, 640}},
                                              {{500, 440}, {504, 500}, {508, 560}, {474, 640}}};
    Lcg rng{5};
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    for (int i = 0; i < 420; ++i) {
        const auto& c = kOutline[i < 320 ? i % 2 : 2 + i % 2];
        const double t = 0.04 + 0.9 * rng.next();
        const synth::Point2 p = cubicAt(c[0], c[1], c[2], c[3], t);
        const synth::Point2 q = cubicAt(c[0], c[1], c[2], c[3], std::min(1.0, t + 0.05));
        const double length = std::hypot(q.x - p.x, q.y - p.y);
        const double tx = (q.x - p.x) / length, ty = (q.y - p.y) / length;  // down the head
        const double nx = (i % 2 == 0 ? 1 : -1) * ty, ny = (i % 2 == 0 ? -1 : 1) * tx;  // inwards
        const double depth = rng.next() < 0.12 ? -1 - 1.5 * rng.next() : 2 + 16 * rng.next();
        const double reach = 30 + 40 * rng.next();
        const synth::Point2 a{p.x + nx * depth, p.y + ny * depth};
        const double end = depth < 0 ? depth * 0.5 : depth * (0.3 + 0.5 * rng.next());
        cairo_move_to(cr, a.x, a.y);
        cairo_curve_to(cr, a.x + tx * reach * 0.35, a.y + ty * reach * 0.35,
                       p.x + tx * reach * 0.7 + nx * end, p.y + ty * reach * 0.7 + ny * end,
                       p.x + tx * reach + nx * end, p.y + ty * reach + ny * end);
        const double light = depth < 0 ? 0 : rng.next();  // past the edge: dark against the wall
        cairo_set_source_rgba(cr, 0.08 + 0.22 * light, 0.05 + 0.14 * light, 0.03 + 0.08 * light,
                              depth < 0 ? 0.22 : 0.25 + 0.3 * rng.next());
        cairo_set_line_width(cr, depth < 0 ? 0.5 : 0.6 + 0.9 * rng.next());
        cairo_stroke(cr);
    }
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    cairo_new_path(cr);
}

void drawHeadSkin(cairo_t* cr, double jawDrop) {
    headPath(cr, jawDrop);
    fillRadial(cr, 300, 400, 10, 330,
               {{0, kSkinLight, 1}, {0.45, kSkin, 1}, {0.8, kSkinShade, 1}, {1, kSkinDeep, 1}}, -40,
               -50);
    cairo_save(cr);
    cairo_clip(cr);
    // Form: the skin turns away from the camera towards the outline. Several wide strokes of
    // little opacity, clipped inside, make a graded rim instead of an edge.
    // Opacity is accumulated in an alpha-only group and the colour applied once: many strokes of
    // low alpha in premultiplied 8-bit colour would drift the hue (towards pink).
    cairo_push_group_with_content(cr, CAIRO_CONTENT_ALPHA);
    for (int k = 0; k < 30; ++k) {
        headPath(cr, jawDrop);
        cairo_set_source_rgba(cr, 0, 0, 0, 0.016);
        cairo_set_line_width(cr, 4 + 2.4 * k);
        cairo_stroke(cr);
    }
    cairo_pattern_t* rim = cairo_pop_group(cr);
    cairo_set_source_rgb(cr, kSkinDeep.r, kSkinDeep.g, kSkinDeep.b);
    cairo_mask(cr, rim);
    cairo_pattern_destroy(rim);
    // the side away from the light, temples, cheeks, under the cheekbones
    softSpot(cr, 470, 430, 70, 220, kSkinDeep, 0.35);
    softSpot(cr, 130, 430, 55, 200, kSkinDeep, 0.22);
    softSpot(cr, 215, 475, 48, 34, {0.88, 0.52, 0.48}, 0.16);
    softSpot(cr, 385, 475, 48, 34, {0.86, 0.50, 0.46}, 0.14);
    softSpot(cr, 300, 230, 120, 70, kSkinLight, 0.35);  // forehead catches the light
    // the cheekbones, lit on top
    softSpot(cr, 222, 438, 54, 24, kSkinLight, 0.30);
    softSpot(cr, 382, 438, 50, 22, kSkinLight, 0.16);
    cairo_restore(cr);
    cairo_new_path(cr);
}

// The eye's opening, about as wide as the space between the eyes (an adult's eye fissure is
// 0.9-1.0 of the intercanthal width).
constexpr double kEyeHalfWidth = 42;
constexpr double kEyeSpacing = 158;  // centre to centre
constexpr double kEyeY = 388;
// Where the lids' curves are steered from, in half-widths: far enough out that the opening is
// open near its corners, as an eye is, not a lens tapering to a point.
constexpr double kLidControl = 0.6;

void eyePath(cairo_t* cr, double cx, double cy) {
    constexpr double w = kEyeHalfWidth;
    cairo_new_path(cr);
    cairo_move_to(cr, cx - w, cy);
    cairo_curve_to(cr, cx - kLidControl * w, cy - 24, cx + kLidControl * w, cy - 24, cx + w,
                   cy - 1);
    cairo_curve_to(cr, cx + kLidControl * w, cy + 15, cx - kLidControl * w, cy + 15, cx - w, cy);
    cairo_close_path(cr);
}

// Lashes along the upper lid, from a quarter of the way out, longer and curled outwards towards
// the outer corner; a few short ones on the lower lid's outer half.
void drawLashes(cairo_t* cr, double cx, double cy, double side, bool closed) {
    constexpr double w = kEyeHalfWidth;
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    Lcg rng{side < 0 ? 3u : 4u};
    for (int k = 0; k < 16; ++k) {
        const double outer = 0.2 + 0.8 * k / 15.0;  // 0 at the inner corner, 1 at the outer
        const double u = side * (2 * outer - 1) * 0.94;
        const double x = cx + u * w;
        const double y = closed ? cy + 9 * (1 - u * u) : cy - 18 * (1 - u * u) - 0.5;
        const double length = (3 + 5 * outer) * (0.8 + 0.4 * rng.next());
        const double dx = side * (0.8 + 3.2 * outer * outer);
        cairo_move_to(cr, x, y);
        if (closed) {
            cairo_curve_to(cr, x + dx * 0.3, y + length * 0.5, x + dx * 0.7, y + length * 0.8,
                           x + dx, y + length * 0.9);
        } else {
            cairo_curve_to(cr, x + dx * 0.2, y - length * 0.5, x + dx * 0.6, y - length * 0.9,
                           x + dx * 1.2, y - length);
        }
    }
    cairo_set_source_rgba(cr, 0.10, 0.06, 0.05, 0.7);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
    if (!closed) {
        for (int k = 0; k < 6; ++k) {
            const double u = side * (0.45 + 0.09 * k);
            const double x = cx + u * w;
            const double y = cy + 11 * (1 - u * u) + 0.5;
            cairo_move_to(cr, x, y);
            cairo_line_to(cr, x + side * 1.2, y + 2.5);
        }
        cairo_set_source_rgba(cr, 0.14, 0.08, 0.06, 0.35);
        cairo_set_line_width(cr, 0.7);
        cairo_stroke(cr);
    }
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
}

void drawEye(cairo_t* cr, double cx, double cy, double side, bool closed) {
    constexpr double w = kEyeHalfWidth;
    softSpot(cr, cx, cy - 4, 66, 40, {0.52, 0.33, 0.29}, 0.30);              // the socket
    softSpot(cr, cx + side * 6, cy - 22, 52, 9, kSkinLight, 0.28);           // brow bone
    softSpot(cr, cx - side * 32, cy + 2, 11, 13, {0.45, 0.28, 0.25}, 0.18);  // towards the nose
    if (closed) {
        eyePath(cr, cx, cy);
        fillLinear(cr, 0, cy - 20, 0, cy + 14,
                   {{0, kSkinShade, 1}, {0.7, kSkin, 1}, {1, kSkinShade, 1}});
        cairo_new_path(cr);
        cairo_move_to(cr, cx - w, cy);
        cairo_curve_to(cr, cx - 0.4 * w, cy + 10, cx + 0.4 * w, cy + 10, cx + w, cy - 1);
        cairo_set_source_rgba(cr, 0.14, 0.08, 0.06, 0.85);
        cairo_set_line_width(cr, 2.2);
        cairo_stroke(cr);
        drawLashes(cr, cx, cy, side, true);
        return;
    }
    eyePath(cr, cx, cy);
    // the white shows to the corners, a little shaded there: a white that fades into skin
    // before the corners makes the eye look (and measure) narrower than it is drawn
    fillRadial(
        cr, cx, cy, 2, 1.6 * w,
        {{0, {0.97, 0.95, 0.93}, 1}, {0.6, {0.92, 0.89, 0.87}, 1}, {1, {0.76, 0.68, 0.66}, 1}});
    cairo_save(cr);
    cairo_clip(cr);
    softSpot(cr, cx - side * (w - 5), cy + 1, 6, 5, {0.78, 0.45, 0.45}, 0.8);  // the caruncle
    const double ix = cx + 1;
    const double iy = cy + 1;
    constexpr double kIris = 16.5;
    cairo_new_path(cr);
    cairo_arc(cr, ix, iy, kIris, 0, 2 * kPi);
    fillRadial(cr, ix, iy, 3, kIris,
               {{0, {0.42, 0.28, 0.15}, 1},
                {0.55, {0.30, 0.18, 0.09}, 1},
                {0.85, {0.20, 0.11, 0.06}, 1},
                {1, {0.10, 0.06, 0.04}, 1}});
    cairo_new_path(cr);
    cairo_arc(cr, ix, iy, 5.8, 0, 2 * kPi);
    cairo_set_source_rgb(cr, 0.04, 0.03, 0.03);
    cairo_fill(cr);
    // the upper lid's shadow on the eyeball
    cairo_rectangle(cr, cx - w - 1, cy - 21, 2 * w + 2, 36);
    fillLinear(cr, 0, cy - 18, 0, cy - 3,
               {{0, {0.25, 0.15, 0.12}, 0.55}, {1, {0.25, 0.15, 0.12}, 0}});
    cairo_new_path(cr);
    softSpot(cr, ix - 5, iy - 6, 3.6, 3.6, {1, 1, 1}, 0.95);  // catch light
    cairo_restore(cr);
    // upper lash line, the lid's crease, the lower lid's rim
    cairo_new_path(cr);
    cairo_move_to(cr, cx - w, cy);
    cairo_curve_to(cr, cx - kLidControl * w, cy - 24, cx + kLidControl * w, cy - 24, cx + w,
                   cy - 1);
    cairo_set_source_rgba(cr, 0.12, 0.07, 0.05, 0.9);
    cairo_set_line_width(cr, 2.6);
    cairo_stroke(cr);
    drawLashes(cr, cx, cy, side, false);
    cairo_move_to(cr, cx - w + 3, cy - 9);
    cairo_curve_to(cr, cx - 0.4 * w, cy - 31, cx + 0.45 * w, cy - 31, cx + w, cy - 10);
    cairo_set_source_rgba(cr, kSkinDeep.r, kSkinDeep.g, kSkinDeep.b, 0.20);
    cairo_set_line_width(cr, 4);
    cairo_stroke(cr);
    cairo_move_to(cr, cx - w, cy);
    cairo_curve_to(cr, cx - kLidControl * w, cy + 15, cx + kLidControl * w, cy + 15, cx + w,
                   cy - 1);
    cairo_set_source_rgba(cr, 0.38, 0.22, 0.19, 0.55);
    cairo_set_line_width(cr, 1.4);
    cairo_stroke(cr);
}

void drawBrow(cairo_t* cr, double cx, double cy, double side, uint32_t seed) {
    // A soft band along the brow, fuller towards the nose: strokes of decreasing width whose
    // opacity adds up in an alpha-only group, then the colour once (no hard edge, no hue drift).
    cairo_push_group_with_content(cr, CAIRO_CONTENT_ALPHA);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    for (int k = 0; k < 8; ++k) {
        const double inner = 1 - k / 8.0;
        cairo_new_path(cr);
        cairo_move_to(cr, cx + side * -46, cy - 21 - 2 * inner);
        cairo_curve_to(cr, cx + side * -20, cy - 33, cx + side * 14, cy - 37,
                       cx + side * (54 - 12 * (1 - inner)), cy - 28 + 2 * (1 - inner));
        cairo_set_source_rgba(cr, 0, 0, 0, 0.11);
        cairo_set_line_width(cr, 1.5 + 1.3 * k);
        cairo_stroke(cr);
    }
    cairo_pattern_t* band = cairo_pop_group(cr);
    cairo_set_source_rgb(cr, 0.22, 0.14, 0.10);
    cairo_mask(cr, band);
    cairo_pattern_destroy(band);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    Lcg rng{seed};
    for (int i = 0; i < 150; ++i) {
        const double t = rng.next();
        const double inner = 1 - t;  // thicker towards the nose
        const double x = cx + side * (-46 + 98 * t);
        const double y =
            cy - 24 - 11 * std::sin(kPi * (0.15 + 0.75 * t)) + (rng.next() - 0.5) * (5 + 3 * inner);
        const double angle = -side * (0.25 + 0.35 * t) + (rng.next() - 0.5) * 0.3;
        const double length = 5 + 3 * rng.next();
        cairo_move_to(cr, x, y);
        cairo_line_to(cr, x + side * std::cos(angle) * length,
                      y + std::sin(angle) * length * 0.6 - 1);
        cairo_set_source_rgba(cr, 0.18, 0.11, 0.08, 0.14 + 0.16 * rng.next());
        cairo_set_line_width(cr, 0.8 + 0.6 * rng.next());
        cairo_stroke(cr);
    }
}

void drawNose(cairo_t* cr) {
    // An adult's nose is about as wide at its wings as the space between the eyes.
    for (const double side : {-1.0, 1.0}) {
        const double lit = side < 0 ? 1 : 0.5;  // the key light is on the image's left
        // the sides of the bridge, in shade on the side away from the light
        softSpot(cr, kCentreX + side * 20, 420, 10, 46, kSkinDeep, side < 0 ? 0.10 : 0.22);
        // the wings: round, lit on top, their crease, and the shadow they cast on the cheek
        softSpot(cr, kCentreX + side * 37, 476, 16, 13, kSkinShade, 0.45);
        softSpot(cr, kCentreX + side * 35, 470, 10, 6, kSkinLight, 0.30 * lit);
        softSpot(cr, kCentreX + side * 50, 478, 6, 13, kSkinDeep, 0.45);
        softSpot(cr, kCentreX + side * 57, 486, 9, 13, kSkinDeep, 0.18 / lit);
        const synth::Point2 nostril = kNostrils[side < 0 ? 0 : 1];
        softSpot(cr, nostril.x, nostril.y, 12, 5.5, {0.26, 0.13, 0.11}, 0.9);
        softSpot(cr, kCentreX + side * 8, 505, 3.5, 11, kSkinShade, 0.10);  // philtrum ridges
        // a hint of the nasolabial fold, no line
        softSpot(cr, kCentreX + side * 62, 512, 7, 30, kSkinDeep, 0.08);
    }
    softSpot(cr, 300, 456, 26, 17, {1, 0.95, 0.9}, 0.22);     // the tip's highlight
    softSpot(cr, 300, 477, 15, 6, kSkinDeep, 0.22);           // under the tip: the columella
    softSpot(cr, 297, 416, 7, 36, {1, 0.95, 0.9}, 0.14);      // bridge highlight
    softSpot(cr, 300, 492, 46, 8, {0.40, 0.24, 0.20}, 0.26);  // shadow under the nose
    softSpot(cr, 300, 505, 7, 9, kSkinShade, 0.10);           // the philtrum's groove
}

// The front hair: over the forehead with a side parting, down to the temples.
void hairFrontPath(cairo_t* cr) {
    cairo_new_path(cr);
    cairo_move_to(cr, 128, 350);
    cairo_curve_to(cr, 110, 220, 180, 92, 300, 90);
    cairo_curve_to(cr, 420, 92, 490, 220, 472, 350);
    cairo_curve_to(cr, 462, 300, 440, 215, 380, 185);
    cairo_curve_to(cr, 340, 170, 300, 178, 282, 168);  // the parting
    cairo_curve_to(cr, 240, 178, 175, 200, 150, 280);
    cairo_curve_to(cr, 142, 305, 136, 330, 128, 350);
    cairo_close_path(cr);
}

void drawHairFront(cairo_t* cr) {
    // the hair's soft shadow on the forehead, a little below it (the key light is above)
    cairo_save(cr);
    cairo_translate(cr, 0, 6);
    hairFrontPath(cr);
    cairo_set_source_rgba(cr, 0.30, 0.18, 0.14, 0.25);
    cairo_fill(cr);
    cairo_restore(cr);
    hairFrontPath(cr);
    fillRadial(cr, 250, 150, 10, 260,
               {{0, kHairLight, 1}, {0.45, kHair, 1}, {1, {0.06, 0.04, 0.03}, 1}}, -20, -30);
    // a hairline is never a sharp edge: feather it with thin, faint strokes
    for (const double width : {7.0, 4.0, 2.0}) {
        cairo_set_source_rgba(cr, kHair.r, kHair.g, kHair.b, 0.18);
        cairo_set_line_width(cr, width);
        cairo_stroke_preserve(cr);
    }
    cairo_save(cr);
    cairo_clip(cr);
    Lcg rng{7};
    for (int i = 0; i < 420; ++i) {
        const double start = rng.next();
        const double x0 = 282 + (rng.next() - 0.5) * 20;
        const double y0 = 100 + 70 * rng.next();
        const double side = start < 0.4 ? -1 : 1;
        const double reach = 120 + 80 * rng.next();
        cairo_move_to(cr, x0, y0);
        cairo_curve_to(cr, x0 + side * reach * 0.5, y0 - 10 + 30 * rng.next(),
                       x0 + side * reach * 0.9, y0 + 60 + 60 * rng.next(), x0 + side * reach,
                       y0 + 180 + 80 * rng.next());
        const double light = rng.next();
        cairo_set_source_rgba(cr, 0.10 + 0.3 * light, 0.06 + 0.2 * light, 0.04 + 0.12 * light,
                              0.12 + 0.12 * rng.next());
        cairo_set_line_width(cr, 0.8 + 1.2 * rng.next());
        cairo_stroke(cr);
    }
    cairo_restore(cr);
    cairo_new_path(cr);
}

}  // namespace

void drawFace(cairo_t* cr, const Posture& posture, bool eyesClosed) {
    const double jawDrop = mouthGeometry(posture).jawDrop;
    drawBackground(cr);
    drawNeck(cr, jawDrop);
    drawBody(cr);
    drawHairBack(cr);
    drawEars(cr);
    drawHeadSkin(cr, jawDrop);
    drawEye(cr, kCentreX - kEyeSpacing / 2, kEyeY, -1, eyesClosed);
    drawEye(cr, kCentreX + kEyeSpacing / 2, kEyeY, 1, eyesClosed);
    drawBrow(cr, kCentreX - kEyeSpacing / 2, kEyeY, -1, 11);
    drawBrow(cr, kCentreX + kEyeSpacing / 2, kEyeY, 1, 23);
    drawNose(cr);
    drawMouth(cr, posture);
    drawHairFront(cr);
}

double jawOutlineY(double x, double jawDrop) {
    const double target = x < kCentreX ? 600 - x : x;
    synth::Point2 previous = jawDeform(kHeadRight[6], jawDrop);
    for (int i = 1; i <= 400; ++i) {
        const synth::Point2 q = jawDeform(
            cubicAt(kHeadRight[6], kHeadRight[7], kHeadRight[8], kHeadRight[9], i / 400.0),
            jawDrop);
        if ((previous.x - target) * (q.x - target) <= 0 && previous.x != q.x) {
            const double f = (target - previous.x) / (q.x - previous.x);
            return previous.y + f * (q.y - previous.y);
        }
        previous = q;
    }
    return previous.y;
}

}  // namespace rosto::presenter
