#pragma once

// A viseme made from one portrait: where its posture (config/presenter/postures.txt) puts the
// portrait's lips, jaw and chin, and the analytic lip lines the inside of the mouth is drawn
// between. The built-in presenter's mouth model (app/presenter/src/mouth_drawing.cpp) measured in
// this face's own mouth width. Internal to the photo builder.

#include "rosto/photo_builder/registration.hpp"
#include "rosto/presenter/postures.hpp"

namespace rosto::photo_builder::portrait {

// The mouth of a portrait at a posture, in the portrait's pixels: a frame across the mouth (its
// centre, the unit vectors across and down), and the lip lines as functions of u in [-1, 1]
// (corner to corner).
struct MouthModel {
    synth::Point2 centre, across, down;
    double halfWidth = 0;  // at the posture
    double scale = 0;      // portrait px per design px (the rest mouth width / 128)
    double aperture = 0, cornerDrop = 0, jawDrop = 0, openHalf = 0;
    presenter::Posture posture;
    double restHalfWidth = 0;
    double restLine[5] = {0, 0, 0, 0, 0};  // the rest inner lip line at u = -1, -0.5, 0, 0.5, 1

    // Down-the-face offsets from `centre` of the inner lips at u.
    double upperInner(double u) const;
    double lowerInner(double u) const;
    double envelope(double u) const;
    synth::Point2 at(double u, double v) const;  // the point at u across, v down
    // (u, v) of a point, u in units of the posture's half width.
    void coordinates(synth::Point2 p, double& u, double& v) const;
};

// `face` is taken to hold the rest posture (a neutral, closed mouth).
MouthModel mouthModel(const Landmarks& face, const presenter::Posture& posture,
                      const presenter::Posture& rest);

// The 68 points at the posture: the outer and inner lips (iBUG 49-68) opened, spread or rounded
// as the model says, the jaw line (5-13) and chin lowered by the jaw, everything else where it is.
Landmarks posed(const Landmarks& face, const presenter::Posture& posture,
                const presenter::Posture& rest);

}  // namespace rosto::photo_builder::portrait
