#include "rosto/synth/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "rosto/synth/detail/pixel_kernels.hpp"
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
    // The dissolve follows the motion: a sharper curve would look crisper but jump more from
    // frame to frame. The renderer sharpens it inside the mouth's opening only (renderMouthRows).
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

// 24.8 fixed point. A warp fitted to anchors far outside the image can send a node anywhere;
// ±2^16 px keeps every later product in int32 and still samples the image's edge.
inline int32_t toFixed(double v) {
    constexpr double kLimit = 65536;
    const double bounded = std::isnan(v) ? 0 : std::clamp(v, -kLimit, kLimit);
    return detail::roundHalfAwayFromZero(bounded * 256);
}

// The widest supported path not wider than asked.
Simd usable(Simd wanted) {
    for (Simd s : {Simd::Avx2, Simd::Sse2}) {
        if (wanted >= s && simdSupported(s)) {
            return s;
        }
    }
    return Simd::Scalar;
}

}  // namespace

Renderer::Renderer(const ImageBase& base, Simd simd) : base_(base), simd_(usable(simd)) {
    const int w = base.cropWidth();
    const int h = base.cropHeight();
    gridW_ = (w - 1) / kGridStep + 2;
    gridH_ = (h - 1) / kGridStep + 2;
    for (NodeMap* m : {&map0_, &map1_}) {
        m->x.resize(static_cast<size_t>(gridW_) * gridH_);
        m->y.resize(m->x.size());
    }
    nodeU_.resize(static_cast<size_t>(gridW_) * 2);
    nodeV_.resize(nodeU_.size());
    rowX_.resize(static_cast<size_t>(gridW_));
    rowY_.resize(static_cast<size_t>(gridW_));
    sample0_.resize(static_cast<size_t>(w) * 4);
    // Outside the spans nothing is ever sampled: those pixels stay black.
    mouth_.assign(static_cast<size_t>(w) * h * 4, 0);
    // The mask's α for R, G, B and 0 for A, so that compositing is one uniform loop over the
    // channels and leaves the face's own alpha as it was.
    channelAlpha_.resize(mouth_.size());
    for (size_t i = 0; i < channelAlpha_.size(); ++i) {
        channelAlpha_[i] = i % 4 == 3 ? 0 : base.mask.pixels[i / 4];
    }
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
        // Whole cells: the vector paths then never fall back to one pixel at a time at the ends.
        // The extra pixels have α = 0: they change no frame.
        spanBegin_[y] = std::min(first, last) / kGridStep * kGridStep;
        spanEnd_[y] = std::min(w, (last + kGridStep - 1) / kGridStep * kGridStep);
    }
    // An anchor where every key image has it is where every frame has it. At most 32 MiB of
    // kept values (the built-in presenter needs 0.2): a huge crop computes the rest every frame.
    const size_t anchors = base.mouths.empty() ? 0 : base.mouths[0].anchors.size();
    const size_t nodes = static_cast<size_t>(gridW_) * gridH_;
    size_t keepable = (size_t{32} << 20) / sizeof(double) / nodes;
    kept_.resize(anchors);
    keptRow_.assign(anchors, nullptr);
    for (size_t j = 0; j < anchors && keepable > 0; ++j) {
        const Point2 p = base.mouths[0].anchors[j];
        if (std::all_of(base.mouths.begin(), base.mouths.end(), [&](const MouthImage& m) {
                return m.anchors.size() == anchors && m.anchors[j].x == p.x &&
                       m.anchors[j].y == p.y;
            })) {
            kept_[j].values.resize(nodes);
            --keepable;
        }
    }
    // Pixel row y interpolates between node rows y / 8 and y / 8 + 1, pixel x between node
    // columns x / 8 and x / 8 + 1.
    nodeBegin_.assign(static_cast<size_t>(gridH_), gridW_);
    nodeEnd_.assign(static_cast<size_t>(gridH_), 0);
    for (int y = 0; y < h; ++y) {
        if (spanBegin_[y] >= spanEnd_[y]) {
            continue;
        }
        for (const int gy : {y / kGridStep, y / kGridStep + 1}) {
            nodeBegin_[gy] = std::min(nodeBegin_[gy], spanBegin_[y] / kGridStep);
            nodeEnd_[gy] = std::max(nodeEnd_[gy], (spanEnd_[y] - 1) / kGridStep + 2);
        }
    }
}

void Renderer::buildMaps(const std::vector<Point2>& frameAnchors, const std::vector<Point2>* image0,
                         const std::vector<Point2>* image1) {
    std::vector<const std::vector<Point2>*> targets;
    NodeMap* maps[2] = {nullptr, nullptr};
    if (image0 != nullptr) {
        targets.push_back(image0);
        maps[targets.size() - 1] = &map0_;
    }
    if (image1 != nullptr) {
        targets.push_back(image1);
        maps[targets.size() - 1] = &map1_;
    }
    const auto warps = RbfWarpSet::fit(frameAnchors, targets, 0, simd_);
    const bool keeping = warps && warps->centreCount() == kept_.size();
    if (keeping) {
        for (size_t j = 0; j < kept_.size(); ++j) {
            KeptKernel& k = kept_[j];
            if (k.values.empty()) {
                continue;
            }
            const Point2 c = warps->centre(j);
            const double r2 = warps->radiusSquared(j);
            if (k.valid && c.x == k.centre.x && c.y == k.centre.y && r2 == k.radiusSquared) {
                continue;
            }
            for (int gy = 0; gy < gridH_; ++gy) {
                if (nodeBegin_[gy] < nodeEnd_[gy]) {
                    warps->kernelRow(j, static_cast<double>(nodeBegin_[gy] * kGridStep), kGridStep,
                                     static_cast<double>(gy * kGridStep),
                                     nodeEnd_[gy] - nodeBegin_[gy],
                                     k.values.data() + static_cast<size_t>(gy) * gridW_ +
                                         static_cast<size_t>(nodeBegin_[gy]),
                                     simd_);
                }
            }
            k.centre = c;
            k.radiusSquared = r2;
            k.valid = true;
        }
    }
    for (int gy = 0; gy < gridH_; ++gy) {
        const int begin = nodeBegin_[gy];
        const int end = nodeEnd_[gy];
        if (begin >= end) {
            continue;
        }
        const double y = static_cast<double>(gy * kGridStep);
        // node gx's values at us[k][gx - begin]
        double* us[2] = {nodeU_.data(), nodeU_.data() + gridW_};
        double* vs[2] = {nodeV_.data(), nodeV_.data() + gridW_};
        if (warps) {
            for (size_t j = 0; keeping && j < kept_.size(); ++j) {
                keptRow_[j] = kept_[j].values.empty()
                                  ? nullptr
                                  : kept_[j].values.data() + static_cast<size_t>(gy) * gridW_ +
                                        static_cast<size_t>(begin);
            }
            warps->evaluateRow(static_cast<double>(begin * kGridStep), kGridStep, y, end - begin,
                               us, vs, simd_, keeping ? keptRow_.data() : nullptr);
        }
        for (size_t k = 0; k < targets.size(); ++k) {
            NodeMap& map = *maps[k];
            for (int gx = begin; gx < end; ++gx) {
                // Degenerate in-between anchors cannot arise from two valid key poses in
                // practice; should they, sample in place rather than fail mid-utterance.
                const double u = warps ? us[k][gx - begin] : static_cast<double>(gx * kGridStep);
                const double v = warps ? vs[k][gx - begin] : y;
                const size_t i = static_cast<size_t>(gy) * gridW_ + gx;
                map.x[i] = toFixed(u);
                map.y[i] = toFixed(v);
            }
        }
    }
}

namespace {

// Nodes [begin, end) of a row of nodes between node rows `top` and `bottom`, at fy / 8 of the
// way: written once, instantiated per instruction set, so that it vectorises.
[[gnu::always_inline]] inline void nodesBetweenBody(const int32_t* __restrict top,
                                                    const int32_t* __restrict bottom, int32_t fy,
                                                    int begin, int end, int32_t* __restrict out) {
    constexpr int kShift = detail::kWarpCellShift;
    for (int g = begin; g < end; ++g) {
        out[g] = (top[g] * (detail::kWarpCell - fy) + bottom[g] * fy) >> kShift;
    }
}

void nodesBetweenPortable(const int32_t* top, const int32_t* bottom, int32_t fy, int begin, int end,
                          int32_t* out) {
    nodesBetweenBody(top, bottom, fy, begin, end, out);
}

#if defined(ROSTO_X86_SIMD)
[[gnu::target("avx2")]] void nodesBetweenAvx2(const int32_t* top, const int32_t* bottom, int32_t fy,
                                              int begin, int end, int32_t* out) {
    nodesBetweenBody(top, bottom, fy, begin, end, out);
}
#endif

void nodesBetween(Simd simd, const int32_t* top, const int32_t* bottom, int32_t fy, int begin,
                  int end, int32_t* out) {
#if defined(ROSTO_X86_SIMD)
    if (simd == Simd::Avx2) {
        nodesBetweenAvx2(top, bottom, fy, begin, end, out);
        return;
    }
#endif
    (void)simd;
    nodesBetweenPortable(top, bottom, fy, begin, end, out);
}

}  // namespace

void Renderer::warpRow(int y, const NodeMap& map, const RgbaImage& source, uint16_t* out,
                       const uint16_t* under, uint32_t blend, int32_t sharpen) {
    static_assert(kGridStep == detail::kWarpCell);
    constexpr int kShift = detail::kWarpCellShift;
    const int gy = y >> kShift;
    const int32_t fy = y & (kGridStep - 1);
    const size_t top = static_cast<size_t>(gy) * gridW_;
    const size_t bottom = top + static_cast<size_t>(gridW_);
    if (spanBegin_[y] >= spanEnd_[y]) {
        return;
    }
    // only the nodes the span's pixels interpolate between
    const int nodeBegin = spanBegin_[y] / kGridStep;
    const int nodeEnd = std::min(gridW_, (spanEnd_[y] - 1) / kGridStep + 2);
    nodesBetween(simd_, map.x.data() + top, map.x.data() + bottom, fy, nodeBegin, nodeEnd,
                 rowX_.data());
    nodesBetween(simd_, map.y.data() + top, map.y.data() + bottom, fy, nodeBegin, nodeEnd,
                 rowY_.data());
    detail::warpRow(simd_, {source.pixels.data(), source.width, source.height}, rowX_.data(),
                    rowY_.data(), spanBegin_[y], spanEnd_[y], out, {under, blend, sharpen});
}

void Renderer::renderMouthRows(const Pose& pose) {
    const int w = base_.cropWidth();
    const int h = base_.cropHeight();
    const auto keys = static_cast<VisemeId>(base_.mouths.size());
    if (pose.from < 0 || pose.from >= keys || pose.to < 0 || pose.to >= keys ||
        pose.anchors.size() != base_.mouths[pose.from].anchors.size()) {
        throw std::invalid_argument(
            "Renderer: the pose names a key image or anchors the base "
            "does not have");
    }
    const uint32_t blend =
        pose.blend > 0 ? static_cast<uint32_t>(std::lround(std::min(pose.blend, 1.0) * 256)) : 0;
    const bool useFrom = blend < 256;
    const bool useTo = blend > 0;
    // Inside the mouth's opening (where a key image's alpha marks it) the dissolve follows the
    // ease once more: the inside of the mouth switches faster than the skin.
    const int32_t sharpen =
        useFrom && useTo
            ? static_cast<int32_t>(std::lround(hermiteEase(std::min(pose.blend, 1.0)) * 256)) -
                  static_cast<int32_t>(blend)
            : 0;
    const synth::RgbaImage& image0 = base_.mouths[pose.from].image;
    // A held pose is its key image as it is: no warp, no second image.
    if (!useTo && pose.anchors == base_.mouths[pose.from].anchors && image0.width == w &&
        image0.height == h) {
        for (int y = 0; y < h; ++y) {
            const size_t row = static_cast<size_t>(y) * w * 4;
            const uint8_t* src = image0.pixels.data() + row;
            uint16_t* dst = mouth_.data() + row;
            for (size_t i = static_cast<size_t>(spanBegin_[y]) * 4;
                 i < static_cast<size_t>(spanEnd_[y]) * 4; ++i) {
                dst[i] = static_cast<uint16_t>(src[i] << 8);
            }
        }
        return;
    }
    buildMaps(pose.anchors, useFrom ? &base_.mouths[pose.from].anchors : nullptr,
              useTo ? &base_.mouths[pose.to].anchors : nullptr);
    for (int y = 0; y < h; ++y) {
        uint16_t* row = mouth_.data() + static_cast<size_t>(y) * w * 4;
        if (useFrom) {
            warpRow(y, map0_, image0, useTo ? sample0_.data() : row, nullptr, 256, 0);
        }
        if (useTo) {
            // dissolved over the first image's samples as it is sampled
            warpRow(y, map1_, base_.mouths[pose.to].image, row, useFrom ? sample0_.data() : nullptr,
                    blend, sharpen);
        }
    }
}

void Renderer::renderMouth(const Pose& pose, RgbaImage& out) {
    renderMouthRows(pose);
    if (out.width != base_.cropWidth() || out.height != base_.cropHeight()) {
        out = RgbaImage(base_.cropWidth(), base_.cropHeight());
    }
    detail::mouthBytes(simd_, mouth_.data(), base_.mask.pixels.data(),
                       static_cast<size_t>(base_.cropWidth()) * base_.cropHeight(),
                       out.pixels.data());
}

void Renderer::renderFrame(const Pose& pose, RgbaImage& out) {
    renderMouthRows(pose);
    if (out.width != base_.face.width || out.height != base_.face.height) {
        out = RgbaImage(base_.face.width, base_.face.height);
    }
    std::memcpy(out.pixels.data(), base_.face.pixels.data(), base_.face.pixels.size());
    const int w = base_.cropWidth();
    for (int y = 0; y < base_.cropHeight(); ++y) {
        const size_t row = static_cast<size_t>(y) * w * 4;
        detail::compositeRow(simd_, mouth_.data() + row, channelAlpha_.data() + row,
                             static_cast<size_t>(spanBegin_[y]) * 4,
                             static_cast<size_t>(spanEnd_[y]) * 4,
                             out.at(base_.cropX, base_.cropY + y));
    }
}

}  // namespace rosto::synth
