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
// exposure), the skin of the cheeks, the lips, and the grain (the standard deviation of the skin's
// luma about its local mean).
struct PhotoLight {
    Rgb sclera{}, skin{}, lips{};
    double grain = 0;
    bool scleraFound = false;
};
PhotoLight lightOf(const synth::RgbaImage& image, const Landmarks& face);

// The colours drawn with, from the light: teeth as the eyes' whites a little darker and warmer,
// the cavity and tongue from the lips' colour.
struct InsideColours {
    Rgb teeth{}, cavity{}, tongue{};
};
InsideColours insideColours(const PhotoLight& light);

// Draws into `region` (pixels of the frame's box `box`) the inside of the mouth that `m` opens,
// bounded by `opening` (the posed inner lip contour, frame pixels), with noise seeded by `seed`.
void drawInside(synth::RgbaImage& region, const Box& box, const MouthModel& m,
                const synth::Contour& opening, const PhotoLight& light, uint32_t seed);

}  // namespace rosto::photo_builder::portrait
