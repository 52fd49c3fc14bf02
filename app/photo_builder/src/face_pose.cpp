// The head's pose from its landmarks: plain geometry, no dlib.

#include <algorithm>
#include <cmath>

#include "rosto/photo_builder/landmarks.hpp"

namespace rosto::photo_builder {

bool FacePose::frontal(double limitDegrees) const {
    return std::abs(yawDegrees) <= limitDegrees && std::abs(rollDegrees) <= limitDegrees;
}

FacePose estimatePose(const FaceLandmarks& face) {
    const auto centre = [&](size_t first) {  // of the six points of one eye
        synth::Point2 c;
        for (size_t i = first; i < first + 6; ++i) {
            c.x += face.points[i].x / 6;
            c.y += face.points[i].y / 6;
        }
        return c;
    };
    const synth::Point2 left = centre(36);  // the eye on the photo's left
    const synth::Point2 right = centre(42);
    constexpr double kDegrees = 180 / 3.14159265358979323846;
    FacePose pose;
    pose.rollDegrees = std::atan2(right.y - left.y, right.x - left.x) * kDegrees;
    // the jaw's sides and the nose tip, measured along the eye line so roll does not count
    const double c = std::cos(pose.rollDegrees / kDegrees);
    const double s = std::sin(pose.rollDegrees / kDegrees);
    const auto along = [&](const synth::Point2& p) { return p.x * c + p.y * s; };
    const double toLeft = along(face.points[30]) - along(face.points[0]);
    const double toRight = along(face.points[16]) - along(face.points[30]);
    if (toLeft + toRight > 0) {
        pose.yawDegrees =
            std::asin(std::clamp((toLeft - toRight) / (toLeft + toRight), -1.0, 1.0)) * kDegrees;
    }
    return pose;
}

}  // namespace rosto::photo_builder
