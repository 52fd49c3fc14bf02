#include "rosto/synth/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "rosto/synth/rbf_warp.hpp"

namespace rosto {

double hermiteEase(double s) {
    return s * s * (3 - 2 * s);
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
    const double h = hermiteEase((timeMs - k0.timeMs) / (k1.timeMs - k0.timeMs));
    pose.from = k0.viseme;
    pose.to = k1.viseme;
    pose.blend = pose.from == pose.to ? 0 : h;
    const auto& a0 = base.mouths[k0.viseme].anchors;
    const auto& a1 = base.mouths[k1.viseme].anchors;
    pose.anchors.resize(a0.size());
    for (size_t i = 0; i < a0.size(); ++i) {
        pose.anchors[i] = {a0[i].x + (a1[i].x - a0[i].x) * h, a0[i].y + (a1[i].y - a0[i].y) * h};
    }
    return pose;
}

namespace {

// Bilinear sample at (sx, sy) in 24.8 fixed point, clamped to the image. Writes R, G, B with 8
// fractional bits (value × 256) so that later stages add no rounding of their own.
inline void sampleBilinear(const RgbaImage& img, int32_t sx, int32_t sy, uint16_t* out) {
    const int32_t maxX = (img.width - 1) << 8;
    const int32_t maxY = (img.height - 1) << 8;
    sx = std::clamp(sx, 0, maxX);
    sy = std::clamp(sy, 0, maxY);
    const int x = sx >> 8;
    const int y = sy >> 8;
    const uint32_t fx = static_cast<uint32_t>(sx & 255);
    const uint32_t fy = static_cast<uint32_t>(sy & 255);
    const int x1 = std::min(x + 1, img.width - 1);
    const int y1 = std::min(y + 1, img.height - 1);
    const uint8_t* row0 = img.pixels.data() + static_cast<size_t>(y) * img.width * 4;
    const uint8_t* row1 = img.pixels.data() + static_cast<size_t>(y1) * img.width * 4;
    const uint8_t* p00 = row0 + x * 4;
    const uint8_t* p01 = row0 + x1 * 4;
    const uint8_t* p10 = row1 + x * 4;
    const uint8_t* p11 = row1 + x1 * 4;
    const uint32_t w00 = (256 - fx) * (256 - fy);
    const uint32_t w01 = fx * (256 - fy);
    const uint32_t w10 = (256 - fx) * fy;
    const uint32_t w11 = fx * fy;  // the four weights sum to 65536
    for (int c = 0; c < 3; ++c) {
        out[c] = static_cast<uint16_t>(
            (p00[c] * w00 + p01[c] * w01 + p10[c] * w10 + p11[c] * w11 + 128) >> 8);
    }
}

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
    sample0_.resize(static_cast<size_t>(w) * 3);
    sample1_.resize(static_cast<size_t>(w) * 3);
    mouth_.resize(static_cast<size_t>(w) * h * 3);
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
    const int gy = y / kGridStep;
    const int32_t fy = y % kGridStep;
    const size_t top = static_cast<size_t>(gy) * gridW_ * 2;
    const size_t bottom = top + static_cast<size_t>(gridW_) * 2;
    for (int gx = 0; gx < gridW_; ++gx) {
        const size_t i = static_cast<size_t>(gx) * 2;
        rowX_[gx] = (map[top + i] * (kGridStep - fy) + map[bottom + i] * fy) / kGridStep;
        rowY_[gx] = (map[top + i + 1] * (kGridStep - fy) + map[bottom + i + 1] * fy) / kGridStep;
    }
    for (int x = spanBegin_[y]; x < spanEnd_[y]; ++x) {
        const int gx = x / kGridStep;
        const int32_t fx = x % kGridStep;
        const int32_t sx = (rowX_[gx] * (kGridStep - fx) + rowX_[gx + 1] * fx) / kGridStep;
        const int32_t sy = (rowY_[gx] * (kGridStep - fx) + rowY_[gx + 1] * fx) / kGridStep;
        sampleBilinear(source, sx, sy, out + static_cast<size_t>(x) * 3);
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
        uint16_t* row = mouth_.data() + static_cast<size_t>(y) * w * 3;
        std::fill(row, row + static_cast<size_t>(w) * 3, uint16_t{0});
        if (useFrom) {
            warpRow(y, map0_, base_.mouths[pose.from].image, useTo ? sample0_.data() : row);
        }
        if (useTo) {
            warpRow(y, map1_, base_.mouths[pose.to].image, useFrom ? sample1_.data() : row);
        }
        if (useFrom && useTo) {
            for (size_t i = static_cast<size_t>(spanBegin_[y]) * 3;
                 i < static_cast<size_t>(spanEnd_[y]) * 3; ++i) {
                row[i] = static_cast<uint16_t>(
                    (sample0_[i] * (256 - blend) + sample1_[i] * blend + 128) >> 8);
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
    for (size_t i = 0; i < n; ++i) {
        uint8_t* dst = &out.pixels[i * 4];
        for (int c = 0; c < 3; ++c) {
            dst[c] = static_cast<uint8_t>((mouth_[i * 3 + c] + 128) >> 8);
        }
        dst[3] = base_.mask.pixels[i];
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
        const uint16_t* src = mouth_.data() + static_cast<size_t>(y) * w * 3;
        const uint8_t* alpha = &base_.mask.pixels[static_cast<size_t>(y) * w];
        for (int x = spanBegin_[y]; x < spanEnd_[y]; ++x) {
            // α·v + (1 − α)·b with v at 8 fractional bits and one rounding at the end
            const uint32_t a = alpha[x];
            for (int c = 0; c < 3; ++c) {
                const uint32_t v = src[x * 3 + c];
                const uint32_t b = dst[x * 4 + c];
                dst[x * 4 + c] =
                    static_cast<uint8_t>((v * a + b * 256 * (255 - a) + 255 * 128) / (255 * 256));
            }
        }
    }
}
}  // namespace rosto
