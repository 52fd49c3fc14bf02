// The inside of a portrait's mouth (portrait_mouth.hpp).

#include "portrait_mouth.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "face_geometry.hpp"
#include "rosto/synth/mask.hpp"
#include "rosto/synth/renderer.hpp"

namespace rosto::photo_builder::portrait {

namespace {

double luma(const Rgb& c) {
    return 0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2];
}

Rgb pixel(const synth::RgbaImage& image, int x, int y) {
    const uint8_t* p =
        image.at(std::clamp(x, 0, image.width - 1), std::clamp(y, 0, image.height - 1));
    return {double(p[0]), double(p[1]), double(p[2])};
}

// The mean of a square patch of half side r about p.
Rgb patchMean(const synth::RgbaImage& image, synth::Point2 p, int r) {
    Rgb sum{0, 0, 0};
    int n = 0;
    for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
            const Rgb c = pixel(image, int(std::lround(p.x)) + dx, int(std::lround(p.y)) + dy);
            for (size_t k = 0; k < 3; ++k) {
                sum[k] += c[k];
            }
            ++n;
        }
    }
    for (auto& v : sum) {
        v /= n;
    }
    return sum;
}

Rgb pixelAt(const uint8_t* p) {
    return {double(p[0]), double(p[1]), double(p[2])};
}

double chromaOf(const Rgb& c) {
    return *std::max_element(c.begin(), c.end()) - *std::min_element(c.begin(), c.end());
}

synth::Point2 between(synth::Point2 a, synth::Point2 b, double t) {
    return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t};
}

}  // namespace

PhotoLight lightOf(const synth::RgbaImage& image, const Landmarks& f) {
    PhotoLight light;
    const double iod = geometry::interOcular(f);
    // the cheeks, half-way between the jaw's side and the nose's wing, below the eyes
    const int r = std::max(1, int(0.05 * iod));
    using namespace dlib68;
    const Rgb left = patchMean(image, between(f[kJawLeftCheek], f[kNostrilLeft], 0.5), r);
    const Rgb right = patchMean(image, between(f[kJawRightCheek], f[kNostrilRight], 0.5), r);
    for (size_t k = 0; k < 3; ++k) {
        light.skin[k] = (left[k] + right[k]) / 2;
    }
    const double skinLuma = luma(light.skin);
    // the eyes' whites: of what the lids enclose, the pixels brighter than the skin and
    // uncoloured (not iris, not lid), their brightest half; at 80-100 px between the eye
    // corners the lids' points enclose mostly iris and skin, and there are none
    std::vector<Rgb> whites;
    for (const size_t first : {size_t(36), size_t(42)}) {
        synth::Contour eye;
        for (size_t i = first; i < first + 6; ++i) {
            eye.push_back(f[i]);
        }
        double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
        for (const auto& p : eye) {
            x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x),
            y1 = std::max(y1, p.y);
        }
        // within the picture, whatever the points (hand-given ones may lie anywhere)
        for (int y = std::max(0, int(y0)); y <= std::min(image.height - 1, int(y1)); ++y) {
            for (int x = std::max(0, int(x0)); x <= std::min(image.width - 1, int(x1)); ++x) {
                if (!synth::insideContour(eye, {x + 0.5, y + 0.5})) {
                    continue;
                }
                const Rgb c = pixel(image, x, y);
                const double l = luma(c);
                if (l > 1.1 * skinLuma && chromaOf(c) < 0.22 * l) {
                    whites.push_back(c);
                }
            }
        }
    }
    std::sort(whites.begin(), whites.end(),
              [](const Rgb& a, const Rgb& b) { return luma(a) > luma(b); });
    light.scleraPixels = int(whites.size());
    const size_t take = whites.size() / 2;
    if (take >= size_t(kScleraPixels / 2)) {
        Rgb sum{0, 0, 0};
        for (size_t i = 0; i < take; ++i) {
            for (size_t k = 0; k < 3; ++k) {
                sum[k] += whites[i][k] / double(take);
            }
        }
        light.sclera = sum;
        light.scleraFound = true;
    } else {  // no white to be seen: a white as bright as the skin allows
        for (size_t k = 0; k < 3; ++k) {
            light.sclera[k] = std::min(255.0, light.skin[k] * 1.35);
        }
    }
    light.teeth = teethColour(light);
    // the lips: half-way between the outer and inner contours, above and below
    Rgb lips{0, 0, 0};
    const std::pair<size_t, size_t> pairs[] = {{50, 61}, {51, 62}, {52, 63},
                                               {56, 65}, {57, 66}, {58, 67}};
    const int lr = std::max(1, int(0.015 * iod));
    for (const auto& [outer, inner] : pairs) {
        const Rgb c = patchMean(image, between(f[outer], f[inner], 0.5), lr);
        for (size_t k = 0; k < 3; ++k) {
            lips[k] += c[k] / 6;
        }
    }
    light.lips = lips;
    // the grain: the skin's luma about its 3x3 mean, on the left cheek
    const synth::Point2 c = between(f[dlib68::kJawLeftCheek], f[dlib68::kNostrilLeft], 0.5);
    double sum = 0, squares = 0;
    int n = 0;
    for (int y = int(c.y) - r; y <= int(c.y) + r; ++y) {
        for (int x = int(c.x) - r; x <= int(c.x) + r; ++x) {
            double local = 0;
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    local += luma(pixel(image, x + dx, y + dy)) / 9;
                }
            }
            const double d = luma(pixel(image, x, y)) - local;
            sum += d, squares += d * d, ++n;
        }
    }
    light.grain = n > 1 ? std::sqrt(std::max(0.0, squares / n - (sum / n) * (sum / n))) : 0;
    return light;
}

Rgb teethColour(const PhotoLight& light) {
    // The photo's white: the sclera's balance where the eyes show enough of it, else the skin's
    // with its own colour taken out (skin under a neutral light is about 1 : 0.80 : 0.68 R:G:B;
    // what differs from that is the light's cast).
    Rgb white{1, 1, 1};
    if (light.scleraFound) {
        white = light.sclera;
    } else {
        const Rgb neutralSkin = {1.0, 0.80, 0.68};
        for (size_t k = 0; k < 3; ++k) {
            white[k] = light.skin[k] / neutralSkin[k];
        }
    }
    const double l = std::max(1.0, luma(white));
    // Teeth are a little warmer than the sclera, their colour faint: a cast kept within 5 %, and
    // never green or blue beyond a trace (a pink skin would otherwise give lilac teeth)
    Rgb cast{};
    for (size_t k = 0; k < 3; ++k) {
        cast[k] = std::clamp(white[k] / l, 0.95, 1.05);
    }
    cast[1] = std::min(cast[1], 1.03 * cast[0]);
    cast[2] = std::min(cast[2], 1.02 * cast[1]);
    const Rgb tint = {1.0, 0.985, 0.93};
    Rgb balance{};
    for (size_t k = 0; k < 3; ++k) {
        balance[k] = cast[k] * tint[k];
    }
    // and brighter than the cheeks as real open mouths show them (1.45-1.8 times their luma),
    // or as bright as the sclera where it is brighter still, never clipped
    const double skinLuma = luma(light.skin);
    const double wanted = std::min(
        236.0, std::max(1.6 * skinLuma, light.scleraFound ? 0.92 * luma(light.sclera) : 0.0));
    const double scale = wanted / std::max(1.0, luma(balance));
    Rgb teeth{};
    for (size_t k = 0; k < 3; ++k) {
        teeth[k] = std::clamp(balance[k] * scale, 0.0, 250.0);
    }
    return teeth;
}

InsideColours insideColours(const PhotoLight& light) {
    InsideColours c;
    // the cavity is the lips' colour in deep shade, the inner lip the lips' colour wet and
    // shaded, the tongue the lips' colour a little lighter and less saturated
    for (size_t k = 0; k < 3; ++k) {
        c.teeth[k] = light.teeth[k];
        c.cavity[k] = light.lips[k] * 0.34;
        c.innerLip[k] = light.lips[k] * 0.62;
        c.tongue[k] = light.lips[k] * 0.82 + light.skin[k] * 0.10;
    }
    return c;
}

namespace {

// Where a pixel of the opening is: u across the mouth, v down, between the inner lips' lines
// top and bottom at u; how far the teeth reach at the middle (their arch shortens them).
struct InsidePoint {
    double u, v, top, bottom, upperTeeth, lowerTeeth;
};

// The seams between teeth, faintly: 1 on a seam, 0 between; `widths` the teeth from the middle
// outwards, in units of the posture's half width.
double seamAt(double u, std::initializer_list<double> widths, double sharp) {
    double x = std::abs(u), edge = 0, best = 1e9;
    for (const double w : widths) {
        best = std::min(best, std::abs(x - edge));
        edge += w;
    }
    best = std::min({best, std::abs(x - edge)});
    return std::exp(-std::pow(best * sharp, 2));
}

// The arch of a tooth row: 1 at the middle, 0 where the teeth turn out of sight at `reach`.
double arch(double u, double reach) {
    return std::pow(std::max(0.0, 1 - std::pow(u / reach, 2)), 0.35);
}

// How far across the upper teeth show, of the half width: to the canines, and for [f v], whose
// lower lip is drawn in under them, only the incisors.
double upperTeethSide(const presenter::Posture& p) {
    return p.tuck > 0 ? 0.58 : 0.74;
}

// The colour drawn at a point of the opening, back to front: the cavity shaded from the lips
// inward (the wet inner lip at the edge, dark only deep in), the tongue, the lower teeth, the
// upper teeth under the upper lip's shadow.
Rgb colourInside(const MouthModel& m, const InsideColours& colours, const InsidePoint& at) {
    const presenter::Posture& p = m.posture;
    const double s = m.scale;
    const double u = at.u, v = at.v, top = at.top, bottom = at.bottom;
    const double gap = std::max(0.5, bottom - top);
    // each part blended in over about a pixel, so that nothing inside has a hard edge
    const double soft = std::max(0.8, 0.6 * s);
    const auto ramp = [&](double d) { return std::clamp(d / soft + 0.5, 0.0, 1.0); };
    const auto mix = [](Rgb& to, const Rgb& from, double w, double gain) {
        for (size_t k = 0; k < 3; ++k) {
            to[k] += (from[k] * gain - to[k]) * w;
        }
    };
    const double across = std::abs(u) / std::max(0.1, m.openHalf);
    // the cavity: the inner lip's colour at the lips, the dark of the mouth only further in
    const double fromLip = std::min(v - top, bottom - v);
    Rgb c = colours.innerLip;
    mix(c, colours.cavity, smoothstep(fromLip / (0.22 * gap + 1.2 * soft)), 1.0);
    for (auto& k : c) {
        k *= 1 - 0.35 * std::pow(std::min(1.0, across), 3);
    }
    // the tongue, behind the lower teeth, its top an arch lit from above
    const double tongueRise = 0.32 + 0.5 * p.tip;
    const double tu = u / (0.8 * m.openHalf);
    const double tongueTop = bottom - gap * tongueRise * (1 - 0.5 * tu * tu);
    if (std::abs(tu) < 1) {
        const double lit = 1 - 0.25 * smoothstep((v - tongueTop) / (0.6 * gap * tongueRise + 1));
        const double edge = smoothstep((v - tongueTop) / (0.12 * gap + soft) + 0.5);
        mix(c, colours.tongue, edge * smoothstep((1 - std::abs(tu)) * 4), lit);
    }
    // the upper lip's shadow falls a little way in
    const double shade = 0.80 + 0.20 * smoothstep((v - top) / (0.3 * gap + 1.5));
    for (auto& k : c) {
        k *= shade;
    }
    // the teeth, each a little rounded (darker at its seams), lit from the front
    const auto ramp2 = [&](double d) { return std::clamp(d / (1.6 * soft) + 0.5, 0.0, 1.0); };
    if (p.lower > 0) {
        const double edge = bottom - at.lowerTeeth * arch(u, 0.62);
        const double seam = seamAt(u, {0.11, 0.11, 0.12}, 10);
        mix(c, colours.teeth, ramp2(v - edge) * ramp((0.62 - std::abs(u)) * m.halfWidth),
            0.84 * (1 - 0.12 * seam) * (0.85 + 0.15 * arch(u, 0.62)));
    }
    if (p.upper > 0) {
        // central incisors wider than the laterals and canines
        const double seam = seamAt(u, {0.17, 0.14, 0.13, 0.12}, 8);
        const double side = upperTeethSide(p);
        const double reach = at.upperTeeth * arch(u, side);
        const double edge = top + reach;
        // in the lip's shadow at the top, the incisal edge a little translucent
        const double t = std::clamp((v - top) / std::max(0.5, reach), 0.0, 1.0);
        const double lit =
            (0.90 + 0.10 * smoothstep(t / 0.3)) * (1 - 0.10 * smoothstep((t - 0.8) / 0.2));
        mix(c, colours.teeth, ramp2(edge - v) * ramp((side - std::abs(u)) * m.halfWidth),
            lit * (0.82 + 0.18 * arch(u, side)) * (1 - 0.14 * seam));
    }
    return c;
}

}  // namespace

void drawInside(synth::RgbaImage& region, const Box& box, const MouthModel& m,
                const synth::Contour& opening, const PhotoLight& light, uint32_t seed) {
    const presenter::Posture& p = m.posture;
    const InsideColours colours = insideColours(light);
    const double s = m.scale;
    // how far the teeth show at the middle: a share of the opening, as in real mouths (the upper
    // incisors about two fifths of an open vowel's opening), and for [f v] down onto the lip
    const double gap = std::max(0.0, m.lowerInner(0) - m.upperInner(0));
    const double tuckBelow = p.tuck * std::max(1.5, 7 * s);
    const double upperTeeth = p.upper * (0.5 * gap + 3 * s) + (p.tuck > 0 ? gap + tuckBelow : 0);
    const double lowerTeeth = p.lower * (0.30 * gap + 2.5 * s);
    // where to look: the opening's box, and for [f v] the band of the lower lip under the teeth
    double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
    for (const auto& q : opening) {
        x0 = std::min(x0, q.x), y0 = std::min(y0, q.y), x1 = std::max(x1, q.x),
        y1 = std::max(y1, q.y);
    }
    const double edgeBand = std::max(3.0, 6 * s);
    y0 -= edgeBand, y1 += edgeBand;
    y1 += p.tuck > 0 ? tuckBelow + 2 : 0;
    Noise noise{seed * 2654435761u + 1};
    for (int y = std::max(0, int(std::floor(y0)) - box.y);
         y <= std::min(box.h - 1, int(std::ceil(y1)) - box.y); ++y) {
        for (int x = std::max(0, int(std::floor(x0)) - box.x);
             x <= std::min(box.w - 1, int(std::ceil(x1)) - box.x); ++x) {
            const synth::Point2 at{double(x + box.x) + 0.5, double(y + box.y) + 0.5};
            double u = 0, v = 0;
            m.coordinates(at, u, v);
            const double top = m.upperInner(u), bottom = m.lowerInner(u);
            // coverage of the opening, 4x4 samples: the lips' edges stay soft
            int inside = 0;
            for (int sy = 0; sy < 4; ++sy) {
                for (int sx = 0; sx < 4; ++sx) {
                    inside += synth::insideContour(
                        opening, {at.x - 0.5 + (sx + 0.5) / 4, at.y - 0.5 + (sy + 0.5) / 4});
                }
            }
            double cover = inside / 16.0;
            uint8_t* out = region.at(x, y);
            if (p.tuck > 0 && v > bottom - 0.5 && std::abs(u) < upperTeethSide(p)) {
                // [f v]: the upper teeth resting on the tucked lower lip, inside its corners,
                // and the lip in their shadow just below
                const double reach = top + upperTeeth * arch(u, upperTeethSide(p));
                const double onLip = std::clamp(reach - v + 0.5, 0.0, 1.0) * p.tuck;
                const double shadow =
                    0.18 * p.tuck * std::clamp(1 - std::abs(v - reach - 0.8) / 1.2, 0.0, 1.0);
                for (size_t k = 0; k < 3; ++k) {
                    out[k] = static_cast<uint8_t>(std::lround(out[k] * (1 - shadow)));
                }
                cover = std::max(cover, onLip);
            }
            if (cover < 1) {
                // the inner edge of the lips, on the lips (and under the opening's soft edge):
                // the portrait's dark line between its closed lips, stretched by the opening,
                // lightened to the wet lip it would be
                const double fromEdge = std::max(0.0, v < top ? top - v : v - bottom);
                if (gap > 0.5 && std::abs(u) < m.openHalf && fromEdge < edgeBand) {
                    // the darker the pixel than the lips, the more: a threshold drew the lip's
                    // own furrows, stretched, as streaks
                    const Rgb lip = pixelAt(out);
                    const double lips = luma(light.lips);
                    const double w = 0.85 * smoothstep(1.2 * (1 - fromEdge / edgeBand)) *
                                     smoothstep((m.openHalf - std::abs(u)) / 0.15) *
                                     smoothstep((0.9 * lips - luma(lip)) / (0.35 * lips));
                    for (size_t k = 0; k < 3; ++k) {
                        const double wet = light.lips[k] * 0.82;
                        out[k] = static_cast<uint8_t>(std::lround(lip[k] + (wet - lip[k]) * w));
                    }
                }
            }
            if (cover <= 0) {
                continue;
            }
            const Rgb c = colourInside(m, colours, {u, v, top, bottom, upperTeeth, lowerTeeth});
            const double grain = light.grain * noise.next();
            for (size_t k = 0; k < 3; ++k) {
                const double drawn = std::clamp(c[k] + grain, 0.0, 255.0);
                out[k] = static_cast<uint8_t>(std::lround(out[k] + (drawn - out[k]) * cover));
            }
        }
    }
}

double Noise::next() {
    double sum = 0;
    for (int i = 0; i < 4; ++i) {
        state ^= state << 13, state ^= state >> 17, state ^= state << 5;
        sum += state / 4294967296.0;
    }
    return (sum - 2) * std::sqrt(3.0);
}

double smoothstep(double t) {
    return synth::hermiteEase(std::clamp(t, 0.0, 1.0));
}

}  // namespace rosto::photo_builder::portrait
