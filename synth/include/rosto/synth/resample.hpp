#pragma once

// Taking pixels out of an image: a sample at any position, with the renderer's bilinear kernel
// (for warping photos and making test images) or a bicubic one (for a portrait's visemes), and a
// rectangular region.

#include <cstdint>

#include "rosto/synth/image.hpp"

namespace rosto::synth {

// The pixel at `p` (pixel centres at whole coordinates), bilinear with 1/128-pixel weights, as
// RGBA8 in out[0..3]. Outside the image the nearest edge is repeated; returns whether `p` was
// inside. `image` must not be empty.
bool sampleBilinear(const RgbaImage& image, Point2 p, uint8_t* out);

// The same with a Catmull-Rom (bicubic) kernel: slower, but a sub-pixel shift keeps most of the
// image's fine detail where bilinear halves it (the photo builder's warps).
bool sampleBicubic(const RgbaImage& image, Point2 p, uint8_t* out);

// The w x h region of `image` whose top-left pixel is (x, y); it must lie inside the image.
RgbaImage cropOf(const RgbaImage& image, int x, int y, int w, int h);

// `layer` (straight alpha) laid over `under` with its top-left pixel at (x, y), as a screen's
// alpha blending does it: c = l·a + u·(1 − a), rounded; the part outside `under` is left out.
void blendOver(RgbaImage& under, const RgbaImage& layer, int x, int y);

}  // namespace rosto::synth
