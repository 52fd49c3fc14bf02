#pragma once

// A frame's rows warped through the renderer's row kernel by a source position given as a
// function of the output pixel: taken at every warp-cell node, linear in between (exact where
// the position is affine along the row, as for a similarity). Shared by the head's motion and
// the expressions.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "rosto/synth/detail/pixel_kernels.hpp"
#include "rosto/synth/image.hpp"
#include "rosto/synth/simd.hpp"

namespace rosto::synth::detail {

class RowWarp {
  public:
    explicit RowWarp(const RgbaImage& source)
        : source_{source.pixels.data(), source.width, source.height},
          nodes_((source.width >> kWarpCellShift) + 2),
          nodeX_(static_cast<size_t>(nodes_)),
          nodeY_(nodeX_.size()),
          row_(static_cast<size_t>(source.width) * 4),
          // whatever the position, well inside 24.8 fixed point: the sampler clamps to the image
          bound_(4.0 * (source.width + source.height)),
          simd_(bestSimd()) {}

    // Pixels [x0, x1) of row y of `out` (the source's size), each sampled (bilinear) at
    // sourceAt(x, y) of the source.
    template <class SourceAt>
    void row(int y, int x0, int x1, SourceAt sourceAt, RgbaImage& out) {
        const int g0 = x0 >> kWarpCellShift, g1 = std::min(nodes_ - 1, (x1 >> kWarpCellShift) + 1);
        for (int g = g0; g <= g1; ++g) {
            const Point2 from =
                sourceAt(static_cast<double>(g * kWarpCell), static_cast<double>(y));
            nodeX_[static_cast<size_t>(g)] =
                roundHalfAwayFromZero(256 * std::clamp(from.x, -bound_, bound_));
            nodeY_[static_cast<size_t>(g)] =
                roundHalfAwayFromZero(256 * std::clamp(from.y, -bound_, bound_));
        }
        warpRow(simd_, source_, nodeX_.data(), nodeY_.data(), x0, x1, row_.data());
        sampleBytes(simd_, row_.data() + static_cast<size_t>(x0) * 4, static_cast<size_t>(x1 - x0),
                    out.at(x0, y));
    }

  private:
    WarpSource source_;
    int nodes_;
    std::vector<int32_t> nodeX_, nodeY_;
    std::vector<uint16_t> row_;
    double bound_;
    Simd simd_;
};

}  // namespace rosto::synth::detail
