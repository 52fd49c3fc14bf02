#pragma once

// Frames from a viseme track and an image base (docs/system.md, "Animation"): anchors move on a
// cubic Hermite ease between key poses, both key images are RBF-warped onto the frame's anchors,
// cross-dissolved, and composited onto the base face through the mask. Integer arithmetic after
// the warp fit, so the same inputs give bit-identical pixels.

#include <cstdint>
#include <vector>

#include "rosto/synth/image.hpp"
#include "rosto/synth/image_base.hpp"
#include "rosto/synth/simd.hpp"
#include "rosto/synth/viseme_track.hpp"

namespace rosto::synth {

// 3s² − 2s³: zero velocity at both key poses.
double hermiteEase(double s);

// What the mouth looks like at one instant: between key images `from` and `to`.
struct Pose {
    VisemeId from = 0;
    VisemeId to = 0;
    double blend = 0;             // cross-dissolve weight of `to`, in [0, 1]
    std::vector<Point2> anchors;  // the frame's anchors, crop coordinates
};

Pose poseAt(const VisemeTrack& track, const ImageBase& base, double timeMs);

// The pose at position s (0..1, before the ease) of the transition from key image `from` to `to`:
// what poseAt gives between two keys.
Pose poseBetween(const ImageBase& base, VisemeId from, VisemeId to, double s);

// Frames that cover `durationMs` at `fps`, frame i showing time i / fps: ceil(duration × fps),
// at least one.
long frameCount(double durationMs, double fps);

class Renderer {
  public:
    // Keeps a reference to `base`; allocates all scratch memory here, none per frame. `simd` is
    // the instruction-set path (all give the same pixels); an unsupported one falls back to the
    // widest supported.
    explicit Renderer(const ImageBase& base, Simd simd = bestSimd());

    // Crop-sized mouth region for callers that composite on the GPU: RGB is the warped,
    // cross-dissolved viseme, A is the mask's α (straight alpha).
    void renderMouth(const Pose& pose, RgbaImage& out);

    // The whole face-sized frame, mouth composited through the mask: α·v + (1 − α)·b.
    void renderFrame(const Pose& pose, RgbaImage& out);

    Simd simd() const { return simd_; }

    static constexpr int kGridStep = 8;  // the warp is evaluated every 8 px and interpolated

  private:
    // The backward maps of a frame (frame pixel → key image) onto one or two key images.
    void buildMaps(const std::vector<Point2>& frameAnchors, const std::vector<Point2>* image0,
                   const std::vector<Point2>* image1);
    // per grid node: source x, y in 24.8 fixed point, row after row
    struct NodeMap {
        std::vector<int32_t> x, y;
    };
    // One row of `source` through `map`, dissolved over `under` if given (detail::Dissolve).
    void warpRow(int y, const NodeMap& map, const RgbaImage& source, uint16_t* out,
                 const uint16_t* under, uint32_t blend, int32_t sharpen);
    void renderMouthRows(const Pose& pose);

    const ImageBase& base_;
    Simd simd_;
    int gridW_ = 0;
    int gridH_ = 0;
    NodeMap map0_, map1_;
    std::vector<double> nodeU_, nodeV_;  // one grid row of a map before rounding, per map
    std::vector<int32_t> rowX_, rowY_;   // one row of nodes interpolated to pixel row y
    // Samples and the mouth result hold R, G, B, A with 8 fractional bits (value × 256).
    std::vector<uint16_t> sample0_;
    std::vector<int> spanBegin_, spanEnd_;  // per row, whole cells holding the pixels with α > 0
    // per grid row, the nodes [nodeBegin_, nodeEnd_) some pixel of a span interpolates from;
    // the warp is evaluated only there (the others stay 0 and are never sampled with)
    std::vector<int> nodeBegin_, nodeEnd_;
    std::vector<uint16_t> mouth_;        // crop-sized
    std::vector<uint8_t> channelAlpha_;  // per crop pixel and channel: α, α, α, 0
    // The kernel values at every grid node of the anchors no key image moves (the collar, the
    // crop's border, the nose: half of the built-in presenter's), for the centre and radius
    // they were computed with; computed again only when a frame's differ.
    struct KeptKernel {
        Point2 centre;
        double radiusSquared = 0;
        bool valid = false;
        std::vector<double> values;  // per grid node; empty for an anchor the key images move
    };
    std::vector<KeptKernel> kept_;
    std::vector<const double*> keptRow_;  // per anchor, one grid row's kept values, or null
};

}  // namespace rosto::synth
