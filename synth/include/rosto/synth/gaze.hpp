#pragma once

// The eyes (issue 47): where the attendant looks. Fixations on the customer's face (one eye, the
// other, the mouth) joined by quick saccades, and a glance toward the panel when options or a
// keypad appear, and back. The iris moves within the eye's opening, found as where the base's
// open eyes differ from its closed ones, so the lids and the corners stay where they are;
// looking down or up carries the lids a little, as real lids follow the eye.

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "rosto/synth/image.hpp"
#include "rosto/synth/image_base.hpp"

namespace rosto::synth {

// Where the eyes look: the iris's shift in widths of the eye's opening, along the picture's axes
// (x to its right, y down). 0,0: straight ahead, at the customer, as the base was made.
struct Gaze {
    double x = 0, y = 0;
    bool ahead() const { return x == 0 && y == 0; }
};

// The bounds no gaze goes beyond: about 20° aside, 12° down or up (an eyeball's 12 mm radius
// over an opening of 30 mm).
inline constexpr double kGazeMaxX = 0.13, kGazeMaxY = 0.08;

// A base's eyes as the gaze moves them: their openings, and how much of a shift each pixel of the
// eye region takes. Empty for a base without closed eyes (no opening is known).
class EyeMap {
  public:
    EyeMap() = default;
    static EyeMap of(const ImageBase& base);

    bool empty() const { return openings_.empty(); }
    struct Opening {
        Point2 centre;      // face pixels
        double width = 0;   // from corner to corner, pixels
        double height = 0;  // from lid to lid
    };
    const std::vector<Opening>& openings() const { return openings_; }

    // Where the point `p` (face pixels) of the frame looking ahead is drawn when the eyes look
    // at `g` (held to the bounds), to first order: a point deep in an opening moves by the whole
    // shift, the lids' edges and the corners stay (across), the lids follow a little (up, down).
    Point2 moved(Point2 p, const Gaze& g) const;

    // The eyes of `frame` (a whole face, eyes open) turned to `g`, in place: each pixel of the
    // eye region sampled back through the shift (bilinear). Ahead changes nothing.
    void turn(RgbaImage& frame, const Gaze& g) const;

  private:
    double across(int x, int y) const;  // region pixels, clamped
    double along(int x, int y) const;
    // the shift (face pixels) at the region pixel (x, y) for `g`
    Point2 shiftAt(double x, double y, const Gaze& g) const;

    int x0_ = 0, y0_ = 0, width_ = 0, height_ = 0;  // the base's eye region
    double unit_ = 0;  // the openings' mean width: a gaze's unit, in pixels
    std::vector<Opening> openings_;
    std::vector<float> across_;  // the share of a sideways shift, per region pixel
    std::vector<float> along_;   // the share of an up-or-down one
};

// Where the eyes look, as a function of time on any clock that never runs backwards:
// deterministic for a seed.
class GazePath {
  public:
    static constexpr double kMinFixationS = 0.6;  // a look at one feature of a face
    static constexpr double kMaxFixationS = 2.4;
    static constexpr double kSaccadeS = 0.04;       // the eyes travel in 20-50 ms
    static constexpr double kGlanceLatencyS = 0.2;  // they follow what appears after 200 ms
    static constexpr double kGlanceHoldS = 0.8;     // and rest on it a moment
    // The customer's face from 60 cm: their eyes 6° apart, their mouth 6° below.
    static constexpr double kFaceEyesX = 0.02, kFaceMouthY = 0.035;

    explicit GazePath(uint32_t seed = 20261224) : random_(seed) { nextFixationAt_ = gap(); }

    Gaze at(double seconds);
    // Look toward `direction` (any length; the picture's axes) `kGlanceLatencyS` after
    // `seconds`, for kGlanceHoldS, then back at the customer.
    void glance(Point2 direction, double seconds);

  private:
    double gap() {
        return std::uniform_real_distribution<double>(kMinFixationS, kMaxFixationS)(random_);
    }
    Gaze shownAt(double seconds) const;
    void moveTo(const Gaze& g, double seconds);
    Gaze nextFixation();

    std::mt19937 random_;
    Gaze from_, to_;
    double movedAt_ = -1e9;
    double nextFixationAt_ = 0;
    int fixation_ = 0;  // 0: between the customer's eyes, 1, 2: one of them, 3: the mouth
    struct Glance {
        Gaze toward;
        double startsAt = 0;
        bool started = false;
    };
    std::optional<Glance> glance_;
};

}  // namespace rosto::synth
