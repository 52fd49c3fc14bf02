#pragma once

// Pixel work the builder needs on photos: reduction by a whole factor, resampling through a
// warp, sharpness. Internal to the photo builder.

#include "rosto/synth/image.hpp"
#include "rosto/synth/mask.hpp"
#include "rosto/synth/rbf_warp.hpp"

namespace rosto::photo_builder::ops {

// Each output pixel the mean of a factor x factor block (a photo reduced without aliasing).
synth::RgbaImage shrink(const synth::RgbaImage& image, int factor);

// Where a point of the full-size photo lands in shrink(photo, factor).
synth::Point2 shrunkPoint(synth::Point2 p, int factor);

// The w x h region at (x, y) of the warped image: pixel q sampled from `source` at
// toSource(q) with bicubic filtering (the photo's detail kept). Returns how many samples fell
// outside `source`.
long resample(const synth::RgbaImage& source, const synth::RbfWarp& toSource, int x, int y, int w,
              int h, synth::RgbaImage& out);

// Variance of the Laplacian of the luminance where `weight` is 255 (a sharpness figure: a
// blurred photo has little high-frequency energy). `weight` is as large as `image`.
double sharpness(const synth::RgbaImage& image, const synth::GreyImage& weight);

// The same within the w x h box at (x, y) (clipped to the image), where `weight` (if given) is
// 255.
double laplacianVariance(const synth::RgbaImage& image, int x, int y, int w, int h,
                         const synth::GreyImage* weight = nullptr);

// Marks the mouth's opening in the alpha of a key image (docs/image-base.md): 255 minus the
// share of each pixel that `opening` covers (4×4 samples, inside by synth::insideContour's
// rule), so a sliver of zero width marks nothing.
void markOpening(synth::RgbaImage& image, const synth::Contour& opening);

}  // namespace rosto::photo_builder::ops
