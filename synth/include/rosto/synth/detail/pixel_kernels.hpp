#pragma once

// The renderer's per-pixel loops, one row at a time, in the three instruction-set paths of
// rosto/synth/simd.hpp. Exposed for the test that holds them bit-identical.

#include <cstddef>
#include <cstdint>

#include "rosto/synth/simd.hpp"

namespace rosto::synth::detail {

constexpr int kWarpCellShift = 3;  // the warp map has a node every 8 pixels
constexpr int kWarpCell = 1 << kWarpCellShift;

// std::lround for |x| < 2^31, inline: GCC calls the library for it, four times per grid node.
// x − trunc(x) is exact there, so halves go as lround sends them.
inline int32_t roundHalfAwayFromZero(double x) {
    const auto whole = static_cast<int32_t>(x);
    const double rest = x - whole;
    return whole + static_cast<int32_t>(rest >= 0.5) - static_cast<int32_t>(rest <= -0.5);
}

// An RGBA8 source image; its byte size must fit in int32 (the AVX2 gathers index with it).
struct WarpSource {
    const uint8_t* pixels = nullptr;
    int32_t width = 0;
    int32_t height = 0;
};

// A cross-dissolve over samples already in a row (values × 256): each new sample s lands as
// (u·(256 − t) + s·t + 128) >> 8 over the value u found at under[i]. No `under`: s as is.
//
// t is `blend`, moved by `sharpen` where the pixel is inside the mouth's opening. A key image
// marks its opening in its alpha (255 outside, 0 inside), so each pixel's opening is
//   o = (o0·(256 − blend) + o1·blend + 128) >> 8,  o0 = 65280 − A(under), o1 = 65280 − A(s),
// and t = blend + ((sharpen·(o >> 8) + 128) >> 8), arithmetically shifted. blend + sharpen must
// lie in 0..256. Opaque key images, or sharpen 0, give t = blend everywhere.
struct Dissolve {
    const uint16_t* under = nullptr;
    uint32_t blend = 256;  // 0..256
    int32_t sharpen = 0;
};

// Samples pixels [begin, end) of one output row. nodeX/nodeY give the source position (24.8
// fixed point) at every kWarpCell-th pixel of the row, node g at pixel g·kWarpCell; in between
// the position is linear. Each sample is bilinear, clamped to the image, and written as R, G, B,
// A × 256 to out[4x..4x+3], dissolved over `over.under` when given.
void warpRow(Simd simd, const WarpSource& source, const int32_t* nodeX, const int32_t* nodeY,
             int begin, int end, uint16_t* out, const Dissolve& over = {});

// The mouth region as RGBA8 with the mask as alpha: dst[i] = (mouth[i] + 128) >> 8 for R, G, B
// and alpha[i / 4] for A, over n pixels.
void mouthBytes(Simd simd, const uint16_t* mouth, const uint8_t* alpha, size_t n, uint8_t* dst);

// Samples as RGBA8: dst[i] = (samples[i] + 128) >> 8 for every channel of n pixels.
void sampleBytes(Simd simd, const uint16_t* samples, size_t n, uint8_t* dst);

// Compositing through the mask: dst[i] = (v·a + b·256·(255 − a) + 255·128) / (255·256) for i
// in [begin, end), v = mouth[i] (× 256), a = alpha[i], b = dst[i]: α·v + (1 − α)·b rounded once.
void compositeRow(Simd simd, const uint16_t* mouth, const uint8_t* alpha, size_t begin, size_t end,
                  uint8_t* dst);

}  // namespace rosto::synth::detail
