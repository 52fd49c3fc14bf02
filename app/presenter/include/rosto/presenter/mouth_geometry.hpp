#pragma once

// Where the built-in presenter's lips, opening and chin are for a posture: what draws the mouth
// (src/mouth_drawing.cpp, beside its definition) and what places its anchors and mask.

#include "rosto/presenter/postures.hpp"
#include "rosto/synth/image.hpp"

namespace rosto::presenter {

// Mouth geometry of a posture, in pixels of the 600x800 design.
struct MouthGeometry {
    double centreX = 0;
    double lipLineY = 0;   // where the lips meet when closed
    double halfWidth = 0;  // corner to centre
    double cornerY = 0;
    double upperOuterY = 0;  // at the centre: P1
    double upperInnerY = 0;
    double lowerInnerY = 0;
    double lowerOuterY = 0;  // at the centre: P2
    double chinY = 0;        // lowest point of the chin: P5
    double jawDrop = 0;
};
MouthGeometry mouthGeometry(const Posture& posture);

// A point of the outer lip contour (the vermilion's edge against the skin; upper or lower lip)
// at u in -1..1 across the mouth, 0 the centre, as the mouth is drawn: design pixels.
synth::Point2 outerLipPoint(const Posture& posture, double u, bool upper);
// The same on the inner lip contour, the edge of the opening.
synth::Point2 innerLipPoint(const Posture& posture, double u, bool upper);

}  // namespace rosto::presenter
