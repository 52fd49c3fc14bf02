// The inside of a portrait's mouth (portrait_mouth.hpp).

#include "portrait_mouth.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "face_geometry.hpp"
#include "rosto/synth/mask.hpp"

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

synth::Point2 between(synth::Point2 a, synth::Point2 b, double t) {
    return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t};
}

// A small, fast, reproducible noise source: the same viseme gets the same grain.
struct Noise {
    uint32_t state;
    double next() {  // about normal, mean 0, deviation 1 (the sum of four uniforms)
        double sum = 0;
        for (int i = 0; i < 4; ++i) {
            state ^= state << 13, state ^= state >> 17, state ^= state << 5;
            sum += state / 4294967296.0;
        }
        return (sum - 2) * std::sqrt(3.0);
    }
};

}  // namespace

PhotoLight lightOf(const synth::RgbaImage& image, const Landmarks& f) {
    PhotoLight light;
    const double iod = geometry::interOcular(f);
    // the eyes' whites: the brightest quarter of what the lids enclose, where it is not coloured
    std::vector<Rgb> inEyes;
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
        for (int y = int(y0); y <= int(y1); ++y) {
            for (int x = int(x0); x <= int(x1); ++x) {
                if (synth::insideContour(eye, {x + 0.5, y + 0.5})) {
                    inEyes.push_back(pixel(image, x, y));
                }
            }
        }
    }
    std::sort(inEyes.begin(), inEyes.end(),
              [](const Rgb& a, const Rgb& b) { return luma(a) > luma(b); });
    const size_t take = inEyes.size() / 4;
    if (take >= 3) {
        Rgb sum{0, 0, 0};
        for (size_t i = 0; i < take; ++i) {
            for (size_t k = 0; k < 3; ++k) {
                sum[k] += inEyes[i][k] / double(take);
            }
        }
        light.sclera = sum;
        light.scleraFound = true;
    }
    // the cheeks, half-way between the jaw's side and the nose's wing, below the eyes
    const int r = std::max(1, int(0.05 * iod));
    using namespace dlib68;
    const Rgb left = patchMean(image, between(f[kJawLeftCheek], f[kNostrilLeft], 0.5), r);
    const Rgb right = patchMean(image, between(f[kJawRightCheek], f[kNostrilRight], 0.5), r);
    for (size_t k = 0; k < 3; ++k) {
        light.skin[k] = (left[k] + right[k]) / 2;
    }
    if (!light.scleraFound) {  // no white to be seen: a white as bright as the skin allows
        for (size_t k = 0; k < 3; ++k) {
            light.sclera[k] = std::min(255.0, light.skin[k] * 1.35);
        }
    }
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

InsideColours insideColours(const PhotoLight& light) {
    InsideColours c;
    // teeth are not as white as the sclera and a little yellower; the cavity is the lips' colour
    // in deep shade, the tongue the lips' colour a little lighter and less saturated
    const Rgb teethTint = {0.95, 0.93, 0.85};
    for (size_t k = 0; k < 3; ++k) {
        c.teeth[k] = light.sclera[k] * teethTint[k];
        c.cavity[k] = light.lips[k] * 0.32;
        c.tongue[k] = light.lips[k] * 0.80 + light.skin[k] * 0.08;
    }
    return c;
}

namespace {

// Where a pixel of the opening is: u across the mouth, v down, between the inner lips' lines
// top and bottom at u; how far the teeth reach.
struct InsidePoint {
    double u, v, top, bottom, upperTeeth, lowerTeeth;
};

// The colour drawn at a point of the opening, shaded: cavity, tongue, lower and upper teeth.
Rgb colourInside(const MouthModel& m, const InsideColours& colours, const InsidePoint& at) {
    const presenter::Posture& p = m.posture;
    const double s = m.scale;
    const double u = at.u, v = at.v, top = at.top, bottom = at.bottom;
    const double upperTeeth = at.upperTeeth, lowerTeeth = at.lowerTeeth;
    const double gap = std::max(0.5, bottom - top);
    const double tongueRise = 0.25 + 0.6 * p.tip;
    // each part blended in over about a pixel, so that nothing inside has a hard edge
    const double soft = std::max(0.7, 0.6 * s);
    const auto ramp = [&](double d) { return std::clamp(d / soft + 0.5, 0.0, 1.0); };
    const auto mix = [](Rgb& to, const Rgb& from, double w, double gain) {
        for (size_t k = 0; k < 3; ++k) {
            to[k] += (from[k] * gain - to[k]) * w;
        }
    };
    const double half = m.halfWidth;
    // the cavity, darkest at its middle, back in the mouth
    const double centre = std::clamp(1 - std::hypot(u, (v - (top + bottom) / 2) / gap), 0.0, 1.0);
    Rgb c = colours.cavity;
    for (auto& k : c) {
        k *= 1 - 0.45 * centre;
    }
    const double tongueTop = bottom - gap * tongueRise;
    const double tu = u / (0.8 * m.openHalf);
    const double depth = std::clamp((v - tongueTop) / (gap * tongueRise + 0.5), 0.0, 1.0);
    mix(c, colours.tongue, ramp(v - tongueTop) * std::clamp((1 - tu * tu) * 3, 0.0, 1.0),
        0.70 + 0.30 * depth);
    if (p.lower > 0) {
        const double edge = bottom - lowerTeeth * (1 - 0.6 * u * u);
        mix(c, colours.teeth, ramp(v - edge) * ramp((0.6 - std::abs(u)) * half), 0.82);
    }
    if (p.upper > 0) {
        // the gaps between the teeth, faintly: incisors about 0.16 of the half width
        const double across = std::abs(u) / 0.16;
        const double seam = std::exp(-std::pow((across - std::round(across)) * 6, 2));
        // the arch: shorter and darker towards the ends as the teeth turn away
        const double arch = std::max(0.0, 1 - std::pow(u / 0.72, 2));
        const double edge = top + upperTeeth * std::pow(arch, 0.35);
        // lit most a third of the way down, darker at the lip and at the edge
        const double t = std::clamp((v - top) / std::max(0.5, upperTeeth), 0.0, 1.0);
        const double lit = t < 0.3 ? 0.85 + 0.15 * t / 0.3 : 1 - 0.12 * (t - 0.3) / 0.7;
        mix(c, colours.teeth, ramp(edge - v) * ramp((0.72 - std::abs(u)) * half),
            lit * (0.65 + 0.35 * arch) * (1 - 0.10 * seam * (std::abs(u) > 0.02 ? 1 : 0)));
    }
    // the upper lip's shadow, and the corners in shade
    const double shade = (0.78 + 0.22 * std::clamp((v - top) / (0.45 * gap + 1), 0.0, 1.0)) *
                         (1 - 0.55 * std::pow(std::min(1.0, std::abs(u)), 4));
    for (auto& k : c) {
        k *= shade;
    }
    return c;
}

}  // namespace

void drawInside(synth::RgbaImage& region, const Box& box, const MouthModel& m,
                const synth::Contour& opening, const PhotoLight& light, uint32_t seed) {
    const presenter::Posture& p = m.posture;
    const InsideColours colours = insideColours(light);
    const double s = m.scale;
    // as the built-in presenter draws them: how far the upper teeth come down, and the lower up
    const double upperTeeth = (12 * p.upper + (p.tuck > 0 ? 4 : 0)) * s;
    const double lowerTeeth = 9 * s * p.lower;
    // where to look: the opening's box, and for [f v] the band of the lower lip under the teeth
    double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
    for (const auto& q : opening) {
        x0 = std::min(x0, q.x), y0 = std::min(y0, q.y), x1 = std::max(x1, q.x),
        y1 = std::max(y1, q.y);
    }
    y1 += p.tuck > 0 ? upperTeeth : 0;
    Noise noise{seed * 2654435761u + 1};
    for (int y = std::max(0, int(std::floor(y0)) - box.y);
         y <= std::min(box.h - 1, int(std::ceil(y1)) - box.y); ++y) {
        for (int x = std::max(0, int(std::floor(x0)) - box.x);
             x <= std::min(box.w - 1, int(std::ceil(x1)) - box.x); ++x) {
            const synth::Point2 at{double(x + box.x) + 0.5, double(y + box.y) + 0.5};
            double u = 0, v = 0;
            m.coordinates(at, u, v);
            const double top = m.upperInner(u), bottom = m.lowerInner(u);
            const bool inTeethBand =
                std::abs(u) < 0.72 && v >= top &&
                v < top + upperTeeth * std::pow(std::max(0.0, 1 - std::pow(u / 0.72, 2)), 0.35);
            // coverage of the opening, 4x4 samples: the lips' edges stay soft
            int inside = 0;
            for (int sy = 0; sy < 4; ++sy) {
                for (int sx = 0; sx < 4; ++sx) {
                    inside += synth::insideContour(
                        opening, {at.x - 0.5 + (sx + 0.5) / 4, at.y - 0.5 + (sy + 0.5) / 4});
                }
            }
            double cover = inside / 16.0;
            if (p.tuck > 0 && inTeethBand && v > bottom) {
                cover =
                    std::max(cover, std::clamp((top + upperTeeth - v) / 1.5, 0.0, 1.0) * p.tuck);
            }
            if (cover <= 0) {
                continue;
            }
            const Rgb c = colourInside(m, colours, {u, v, top, bottom, upperTeeth, lowerTeeth});
            uint8_t* out = region.at(x, y);
            const double grain = light.grain * noise.next();
            for (size_t k = 0; k < 3; ++k) {
                const double drawn = std::clamp(c[k] + grain, 0.0, 255.0);
                out[k] = static_cast<uint8_t>(std::lround(out[k] + (drawn - out[k]) * cover));
            }
        }
    }
}

}  // namespace rosto::photo_builder::portrait
