#pragma once

// Expressions as a layer over the visemes (issue 47): a smile (the mouth's corners up and out,
// the cheeks raised, the lower lids a little up), attention (the brows raised) and concern (the
// inner brows up, the lips pressed a little). Each is a smooth displacement of the composited
// frame about the face's features, so it works on any base, drawn or photographed, and the
// viseme keeps its shape under it: a smiling [u] still rounds, narrower than a smiling [i].

#include <optional>
#include <utility>
#include <vector>

#include "rosto/synth/image.hpp"
#include "rosto/synth/image_base.hpp"

namespace rosto::synth {

// How much of each expression the face shows, each 0..1 (all 0: neutral).
struct Expression {
    double smile = 0, attentive = 0, concern = 0;
    // How much of it the mouth takes, 0..1: less keeps a lip reader's visemes as they are.
    double mouth = 1;
    bool neutral() const { return smile == 0 && attentive == 0 && concern == 0; }
};

// Where an expression moves a face in one frame, in face pixels: the mouth's corners as the
// frame's viseme has them, the eyes' centres (from the base's eye region; none without one),
// and the unit of every size, the distance between the eyes.
struct FaceFeatures {
    Point2 rightCorner, leftCorner;  // P3, P4
    double restMouthWidth = 0;       // P3-P4 at rest
    std::optional<std::pair<Point2, Point2>> eyes;
    double unit = 0;
    SmileShape smile;  // the base's own, or an average face's
};

// The features of `base` with its mouth at `anchors` (crop pixels, a pose's); empty anchors:
// the rest pose.
FaceFeatures featuresOf(const ImageBase& base, const std::vector<Point2>& anchors);

// Where the point `p` of the neutral frame is drawn under `e` (face pixels).
Point2 expressed(const Expression& e, const FaceFeatures& f, Point2 p);

// `frame` with `e` laid on (each pixel sampled back through the displacement, bilinear); a
// neutral expression copies it byte for byte.
void applyExpression(const RgbaImage& frame, const Expression& e, const FaceFeatures& f,
                     RgbaImage& out);

// An expression moving to another over kRampS (eased), on any clock that never runs backwards.
class ExpressionBlend {
  public:
    static constexpr double kRampS = 0.3;  // the onset and the release: 200-400 ms
    // From what it shows at `seconds`, towards `e`; the target it has already changes nothing.
    void target(const Expression& e, double seconds);
    Expression at(double seconds) const;

  private:
    Expression from_, to_;
    double since_ = -1e9;
};

}  // namespace rosto::synth
