#pragma once

// Sampling an image at any position, with the renderer's bilinear kernel: for warping photos
// (registration) and making test images.

#include <cstdint>

#include "rosto/synth/image.hpp"

namespace rosto::synth {

// The pixel at `p` (pixel centres at whole coordinates), bilinear with 1/128-pixel weights, as
// RGBA8 in out[0..3]. Outside the image the nearest edge is repeated; returns whether `p` was
// inside. `image` must not be empty.
bool sampleBilinear(const RgbaImage& image, Point2 p, uint8_t* out);

}  // namespace rosto::synth
