#pragma once

// What the builder reads off the 68 landmarks: the method's anchors, the mask's contours, how
// open the eyes are. Internal to the photo builder.

#include <optional>
#include <string>
#include <vector>

#include "rosto/photo_builder/registration.hpp"
#include "rosto/synth/image_base.hpp"
#include "rosto/synth/mask.hpp"

namespace rosto::photo_builder::geometry {

// P1-P5 of docs/system.md, then J1, J2 on the jaw line (it moves with the jaw), L1-L8 on the
// outer lip contour, J3, J4 on the jaw line nearer the chin and I1-I6 on the inner lip contour
// (pairs kept 2 px apart), in the landmarks' coordinates. P3 is the person's right mouth corner
// (iBUG 49: the photo's left), as in the built-in presenter.
std::vector<synth::Point2> mouthAnchors(const Landmarks& face);
// Their names, then E1-E6: fixed points on the crop's border (corners and the sides half-way
// down), so that the morph leaves the crop's edges where they are.
std::vector<std::string> anchorNames();
std::vector<synth::Point2> borderAnchors(int cropWidth, int cropHeight);

// N1-N3: the nose's base (iBUG 32, 34, 36: the wings and where the columella meets the lip),
// which the mouth does not move; the builder fixes them where the base face has them.
std::vector<synth::Point2> noseAnchors(const Landmarks& face);
std::vector<std::string> noseAnchorNames();

// The mouth's opening: the inner lip contour (iBUG 61-68) as a closed Catmull-Rom curve, a few
// points per landmark, so that the opening is not an octagon. Zero area on a closed mouth.
synth::Contour innerLipContour(const Landmarks& face);

// The points the mask must cover: the outer lips and the lower jaw line (iBUG 5-13, 49-60).
std::vector<synth::Point2> mouthAndChin(const Landmarks& face);

// The convex hull of `points` grown by `margin` pixels all round (a Minkowski sum with a
// 24-sided disc): the mask's contours.
synth::Contour grownHull(const std::vector<synth::Point2>& points, double margin);

// The eye aspect ratio averaged over both eyes: about 0.25-0.35 open, under 0.2 closing.
double eyeOpening(const Landmarks& face);

double interOcular(const Landmarks& face);

// How far apart the eyes' centres are (the means of their six points): the unit of an
// expression's shifts (synth::FaceFeatures::unit), about 0.7 of interOcular's corner to corner.
double eyeCentresApart(const Landmarks& face);

// The sitter's smile: how far the smiling face's mouth corners (registered onto the neutral
// face) went out and up, and its lower lids up, in the neutral face's eyeCentresApart,
// each held to 0..synth::kMaxSmileShift; none when the corners did not rise (no smile).
std::optional<synth::SmileShape> smileOf(const Landmarks& neutral, const Landmarks& smiling);

}  // namespace rosto::photo_builder::geometry
