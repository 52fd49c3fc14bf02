#pragma once

// The inside of the mouth, which one photo does not have: cavity, teeth, tongue, and the upper
// teeth on the lower lip for [f v], drawn into a viseme made from a portrait, in colours, light
// and grain taken from that portrait. Internal to the photo builder.

#include <array>
#include <cstdint>

#include "build_steps.hpp"
#include "portrait_geometry.hpp"
#include "rosto/synth/mask.hpp"

namespace rosto::photo_builder::portrait {

using Rgb = std::array<double, 3>;

// What the portrait says about its light and colour: the eyes' whites (white balance and
// exposure) where enough of them shows, the skin of the cheeks, the lips, the grain (the
// standard deviation of the skin's luma about its local mean), and from these the teeth's.
struct PhotoLight {
    Rgb sclera{}, skin{}, lips{}, teeth{};
    double grain = 0;
    bool scleraFound = false;
    int scleraPixels = 0;  // uncoloured pixels brighter than the skin between the lids
};
PhotoLight lightOf(const synth::RgbaImage& image, const Landmarks& face);

// Fewer eye-white pixels than this, and the teeth are coloured from the skin's light.
inline constexpr int kScleraPixels = 24;

// The teeth: the photo's white balance (the sclera's, else the skin's cast), low in chroma,
// 1.6 times the cheeks' luma or the sclera's, whichever is brighter, and never clipped.
Rgb teethColour(const PhotoLight& light);

// The colours drawn with, from the light: the teeth's, and the cavity, the inner lips and the
// tongue from the lips' colour.
struct InsideColours {
    Rgb teeth{}, cavity{}, innerLip{}, tongue{};
};
InsideColours insideColours(const PhotoLight& light);

// A small, fast, reproducible noise source: the same picture gets the same grain.
struct Noise {
    uint32_t state;
    double next();  // about normal, mean 0, deviation 1 (the sum of four uniforms)
};

// synth::hermiteEase clamped: 0 below 0, 1 above 1, smooth between (3t² - 2t³).
double smoothstep(double t);

// Draws into `region` (pixels of the frame's box `box`) the inside of the mouth that `m` opens,
// bounded by `opening` (the posed inner lip contour, frame pixels), with noise seeded by `seed`.
void drawInside(synth::RgbaImage& region, const Box& box, const MouthModel& m,
                const synth::Contour& opening, const PhotoLight& light, uint32_t seed);

}  // namespace rosto::photo_builder::portrait
