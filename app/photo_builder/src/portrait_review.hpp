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
};

struct MadeReview {
    std::vector<VisemeReview> visemes;  // the tables' order
    double skinGradient = 0;            // the photo's own, on its cheeks
};

// `made[v].points` is the geometry viseme v was warped to, in the base face's pixels.
MadeReview reviewMadeVisemes(const synth::ImageBase& base, const std::vector<Registered>& made,
                             double iod, const LandmarkDetector& detector);

// Notes (and a warning for a seam) in the report: mean and worst of each figure.
void reportReview(const MadeReview& review, const synth::PhoneticTables& tables,
                  BuildReport& report);

}  // namespace rosto::photo_builder
