#pragma once

// Registration of a photo onto the base face (docs/system.md, "Registration"): the RBF warp fitted
// on landmarks that do not move in speech — the four eye corners, the nose bridge, tip and
// nostrils (iBUG points 37, 40, 43, 46, 28-31, 32, 34, 36), never the lips or the jaw. The
// warp is smoothed: detected points are off by a pixel or two, and an exact fit through that
// noise would bend the mouth region; what the points still disagree by is the residual.

#include <optional>
#include <vector>

#include "rosto/photo_builder/landmarks.hpp"
#include "rosto/synth/rbf_warp.hpp"

namespace rosto::photo_builder {

using Landmarks = std::array<synth::Point2, kLandmarks>;

// The reference points' indices (0-based) into the 68.
const std::vector<int>& referencePointIndices();

struct Registration {
    synth::RbfWarp toPhoto;     // base-face pixel → photo pixel (for resampling)
    synth::RbfWarp toBase;      // photo pixel → base-face pixel (for moving the photo's points)
    double residualMeanPx = 0;  // |toBase(photo point) − base point| at the reference points
    double residualMaxPx = 0;
};

// Nullopt when the reference points are degenerate (two at one place, all on one line).
std::optional<Registration> registerOnto(const Landmarks& base, const Landmarks& photo);

}  // namespace rosto::photo_builder
