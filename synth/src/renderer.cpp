#include "rosto/synth/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "rosto/synth/detail/bilinear.hpp"
#include "rosto/synth/rbf_warp.hpp"

namespace rosto::synth {

double hermiteEase(double s) {
    return s * s * (3 - 2 * s);
}

long frameCount(double durationMs, double fps) {
    // the epsilon keeps an exact multiple (540 ms at 50 fps) from gaining a frame to rounding
    return std::max(1L, static_cast<long>(std::ceil(durationMs * fps / 1000 - 1e-9)));
}

Pose poseAt(const VisemeTrack& track, const ImageBase& base, double timeMs) {
    const auto& keys = track.keys;
    Pose pose;
    if (keys.empty()) {
        throw std::invalid_argument("poseAt: the viseme track has no key poses");
    }
    const auto after = std::upper_bound(keys.begin(), keys.end(), timeMs,
                                        [](double t, const KeyPose& k) { return t < k.timeMs; });
    if (after == keys.begin() || after == keys.end()) {
        const KeyPose& k = after == keys.begin() ? keys.front() : keys.back();
        pose.from = pose.to = k.viseme;
        pose.anchors = base.mouths[k.viseme].anchors;
        return pose;
    }
    const KeyPose& k0 = *(after - 1);
    const KeyPose& k1 = *after;  // k1.timeMs > timeMs >= k0.timeMs, so the interval is not empty
    return poseBetween(base, k0.viseme, k1.viseme, (timeMs - k0.timeMs) / (k1.timeMs - k0.timeMs));
}

Pose poseBetween(const ImageBase& base, VisemeId from, VisemeId to, double s) {
    const double h = hermiteEase(s);
    Pose pose;
    pose.from = from;
    pose.to = to;
    // The dissolve follows the motion. Measured with make-presenter --fidelity: mean PSNR 34.23
    // dB so; 34.43 with the ease applied once more (sharper), 33.15 switching at half-way. The
    // sharper curve's 0.2 dB cost smoothness: the largest change between two frames grew by a
    // fifth (SyncLoop.BargeInSilencesAndTheMouthMorphsToRest), so it is not used.
    pose.blend = from == to ? 0 : h;
    const auto& a0 = base.mouths[from].anchors;
    const auto& a1 = base.mouths[to].anchors;
    pose.anchors.resize(a0.size());
    for (size_t i = 0; i < a0.size(); ++i) {
        pose.anchors[i] = {a0[i].x + (a1[i].x - a0[i].x) * h, a0[i].y + (a1[i].y - a0[i].y) * h};
    }
    return pose;
}

namespace {

inline int32_t toFixed(double v) {
    return static_cast<int32_t>(std::lround(v * 256));
}

}  // namespace

Renderer::Renderer(const ImageBase& base) : base_(base) {
    const int w = base.cropWidth();
    const int h = base.cropHeight();
    gridW_ = (w - 1) / kGridStep + 2;
    gridH_ = (h - 1) / kGridStep + 2;
    map0_.resize(static_cast<size_t>(gridW_) * gridH_ * 2);
    map1_.resize(map0_.size());
    rowX_.resize(static_cast<size_t>(gridW_));
    rowY_.resize(static_cast<size_t>(gridW_));
    sample0_.resize(static_cast<size_t>(w) * 4);
    sample1_.resize(static_cast<size_t>(w) * 4);
    mouth_.resize(static_cast<size_t>(w) * h * 4);
    spanBegin_.assign(static_cast<size_t>(h), 0);
    spanEnd_.assign(static_cast<size_t>(h), 0);
    for (int y = 0; y < h; ++y) {
        int first = w;
        int last = 0;
        for (int x = 0; x < w; ++x) {
            if (base.mask.at(x, y) != 0) {
                first = std::min(first, x);
                last = x + 1;
            }
        }
        spanBegin_[y] = std::min(first, last);
        spanEnd_[y] = last;
    }
}

void Renderer::buildMap(const std::vector<Point2>& frameAnchors,
                        const std::vector<Point2>& imageAnchors, std::vector<int32_t>& map) const {
    // Backward mapping: for each frame pixel, where to sample the key image.
    const auto warp = RbfWarp::fit(frameAnchors, imageAnchors);
    for (int gy = 0; gy < gridH_; ++gy) {
        for (int gx = 0; gx < gridW_; ++gx) {
            const Point2 p{static_cast<double>(gx * kGridStep),
                           static_cast<double>(gy * kGridStep)};
            // Degenerate in-between anchors cannot arise from two valid key poses in practice;
            // should they, sample in place rather than fail mid-utterance.
            const Point2 q = warp ? (*warp)(p) : p;
            const size_t i = (static_cast<size_t>(gy) * gridW_ + gx) * 2;
            map[i] = toFixed(q.x);
            map[i + 1] = toFixed(q.y);
        }
    }
}

void Renderer::warpRow(int y, const std::vector<int32_t>& map, const RgbaImage& source,
                       uint16_t* out) {
    constexpr int kShift = 3;  // log2(kGridStep)
    static_assert(1 << kShift == kGridStep);
    const int gy = y >> kShift;
    const int32_t fy = y & (kGridStep - 1);
    const size_t top = static_cast<size_t>(gy) * gridW_ * 2;
    const size_t bottom = top + static_cast<size_t>(gridW_) * 2;
    for (int gx = 0; gx < gridW_; ++gx) {
        const size_t i = static_cast<size_t>(gx) * 2;
        rowX_[gx] = (map[top + i] * (kGridStep - fy) + map[bottom + i] * fy) >> kShift;
        rowY_[gx] = (map[top + i + 1] * (kGridStep - fy) + map[bottom + i + 1] * fy) >> kShift;
    }
    const int32_t maxX = (source.width - 1) << 8;
    const int32_t maxY = (source.height - 1) << 8;
    const int stride = source.width * 4;
    const uint8_t* pixels = source.pixels.data();
    const int begin = spanBegin_[y];
    const int end = spanEnd_[y];
    for (int x = begin; x < end;) {
        // Within one grid cell the map is linear in x: step it by a constant.
        const int gx = x >> kShift;
        const int cellEnd = std::min(end, (gx + 1) << kShift);
        const int32_t fx = x & (kGridStep - 1);
        int32_t sx8 = rowX_[gx] * kGridStep + (rowX_[gx + 1] - rowX_[gx]) * fx;
        int32_t sy8 = rowY_[gx] * kGridStep + (rowY_[gx + 1] - rowY_[gx]) * fx;
        const int32_t dx = rowX_[gx + 1] - rowX_[gx];
        const int32_t dy = rowY_[gx + 1] - rowY_[gx];
        for (; x < cellEnd; ++x, sx8 += dx, sy8 += dy) {
            const int32_t sx = std::clamp(sx8 >> kShift, 0, maxX);
            const int32_t sy = std::clamp(sy8 >> kShift, 0, maxY);
            const int ix = sx >> 8;
            const int iy = sy >> 8;
            const uint8_t* row0 = pixels + static_cast<ptrdiff_t>(iy) * stride;
            const uint8_t* row1 = sy < maxY ? row0 + stride : row0;
            const int x0 = ix * 4;
            const int x1 = sx < maxX ? x0 + 4 : x0;
            detail::bilinear(row0, row1, x0, x1, static_cast<uint32_t>(sx & 255) >> 1,
                             static_cast<uint32_t>(sy & 255) >> 1,
                             out + static_cast<size_t>(x) * 4);
        }
    }
}

void Renderer::renderMouthRows(const Pose& pose) {
    const int w = base_.cropWidth();
    const int h = base_.cropHeight();
    const uint32_t blend =
        static_cast<uint32_t>(std::lround(std::clamp(pose.blend, 0.0, 1.0) * 256));
    const bool useFrom = blend < 256;
    const bool useTo = blend > 0;
    if (useFrom) {
        buildMap(pose.anchors, base_.mouths[pose.from].anchors, map0_);
    }
    if (useTo) {
        buildMap(pose.anchors, base_.mouths[pose.to].anchors, map1_);
    }
    for (int y = 0; y < h; ++y) {
        uint16_t* row = mouth_.data() + static_cast<size_t>(y) * w * 4;
        // Outside the mask's span nothing is sampled: keep those pixels black.
        std::fill(row, row + static_cast<size_t>(spanBegin_[y]) * 4, uint16_t{0});
        std::fill(row + static_cast<size_t>(spanEnd_[y]) * 4, row + static_cast<size_t>(w) * 4,
                  uint16_t{0});
        if (useFrom) {
            warpRow(y, map0_, base_.mouths[pose.from].image, useTo ? sample0_.data() : row);
        }
        if (useTo) {
            warpRow(y, map1_, base_.mouths[pose.to].image, useFrom ? sample1_.data() : row);
        }
        if (useFrom && useTo) {
            const size_t begin = static_cast<size_t>(spanBegin_[y]) * 4;
            const size_t end = static_cast<size_t>(spanEnd_[y]) * 4;
            const uint16_t* __restrict s0 = sample0_.data();
            const uint16_t* __restrict s1 = sample1_.data();
            uint16_t* __restrict dst = row;
            const uint32_t keep = 256 - blend;
            for (size_t i = begin; i < end; ++i) {
                dst[i] = static_cast<uint16_t>((s0[i] * keep + s1[i] * blend + 128) >> 8);
            }
        }
    }
}

void Renderer::renderMouth(const Pose& pose, RgbaImage& out) {
    renderMouthRows(pose);
    if (out.width != base_.cropWidth() || out.height != base_.cropHeight()) {
        out = RgbaImage(base_.cropWidth(), base_.cropHeight());
    }
    const size_t n = static_cast<size_t>(base_.cropWidth()) * base_.cropHeight();
    const uint16_t* __restrict src = mouth_.data();
    uint8_t* __restrict dst = out.pixels.data();
    for (size_t i = 0; i < n * 4; ++i) {  // uniform, so the compiler vectorises it
        dst[i] = static_cast<uint8_t>((src[i] + 128) >> 8);
    }
    const uint8_t* __restrict alpha = base_.mask.pixels.data();
    for (size_t i = 0; i < n; ++i) {
        dst[i * 4 + 3] = alpha[i];
    }
}

void Renderer::renderFrame(const Pose& pose, RgbaImage& out) {
    renderMouthRows(pose);
    if (out.width != base_.face.width || out.height != base_.face.height) {
        out = RgbaImage(base_.face.width, base_.face.height);
    }
    std::memcpy(out.pixels.data(), base_.face.pixels.data(), base_.face.pixels.size());
    const int w = base_.cropWidth();
    for (int y = 0; y < base_.cropHeight(); ++y) {
        uint8_t* dst = out.at(base_.cropX, base_.cropY + y);
        const uint16_t* src = mouth_.data() + static_cast<size_t>(y) * w * 4;
        const uint8_t* alpha = &base_.mask.pixels[static_cast<size_t>(y) * w];
        for (int x = spanBegin_[y]; x < spanEnd_[y]; ++x) {
            // α·v + (1 − α)·b with v at 8 fractional bits and one rounding at the end
            const uint32_t a = alpha[x];
            for (int c = 0; c < 3; ++c) {
                const uint32_t v = src[x * 4 + c];
                const uint32_t b = dst[x * 4 + c];
                dst[x * 4 + c] =
                    static_cast<uint8_t>((v * a + b * 256 * (255 - a) + 255 * 128) / (255 * 256));
            }
        }
    }
}
}  // namespace rosto::synth
