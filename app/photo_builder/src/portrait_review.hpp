#pragma once

// The made visemes looked at with an eye that did not make them: dlib's landmarks on each one
// against the geometry the warp was given, and the mask's edge against the photo's own skin.
// Internal to the photo builder.

#include <vector>

#include "build_steps.hpp"

namespace rosto::photo_builder {

struct VisemeReview {
    bool found = false;
    double openingError = 0;  // dlib's inner-lip opening minus the one asked for, eye distances
    double widthError = 0;    // the same for the mouth's width (corner to corner)
    double seam = 0;          // the strongest mean gradient across the mask's edge
    // Measures on the photo itself: of the opening's brightest quarter (where teeth show), its
    // luma against the cheeks' and its chroma (max minus min channel); -1 where the opening is
    // too small to have one. And the chin's Laplacian variance against the portrait's.
    double teethCheek = -1, teethChroma = -1;
    double chinSharpness = -1;
};

struct MadeReview {
    std::vector<VisemeReview> visemes;  // the tables' order
    double skinGradient = 0;            // the photo's own, on its cheeks
    double cheekLuma = 0;               // the portrait's cheeks
    bool dlibRun = true;                // false when every point was given by hand
};

// Below these the made visemes are warned of: the teeth against the cheeks in [a e ɛ i1], and
// the chin's sharpness against the portrait's.
inline constexpr double kTeethOverCheek = 1.0;
inline constexpr double kChinSharpnessKept = 0.85;

// `made[v].points` is the geometry viseme v was warped to, in the base face's pixels,
// `portrait` the portrait's own points there and `cheekLuma` its cheeks' (the builder's
// PhotoLight); dlib is run on them unless `detector` is null.
MadeReview reviewMadeVisemes(const synth::ImageBase& base, const std::vector<Registered>& made,
                             const Landmarks& portrait, double cheekLuma, double iod,
                             const LandmarkDetector* detector);

// The chin: below the lower lip to just above the jaw's lowest point, as wide as the lower lip
// is at rest; in `face`'s pixels, from its points (it moves down as the jaw drops).
Box chinBox(const Landmarks& face);

// Notes (and a warning for a seam) in the report: mean and worst of each figure.
void reportReview(const MadeReview& review, const synth::PhoneticTables& tables,
                  BuildReport& report);

// The measures on the photo as one summary line, and a warning for each below its bound.
void reportPhotoMeasures(const MadeReview& review, const synth::PhoneticTables& tables,
                         BuildReport& report);

}  // namespace rosto::photo_builder
