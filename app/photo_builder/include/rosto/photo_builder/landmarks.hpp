#pragma once

// Faces and their 68 landmarks in a photo, with dlib's HOG face detector and its 68-point shape
// predictor (the iBUG 300-W scheme: 1-17 jaw, 18-27 brows, 28-36 nose, 37-48 eyes, 49-68 lips;
// here indexed 0-67). dlib is in src/dlib_landmarks.cpp only: it is slow to compile.

#include <array>
#include <filesystem>
#include <memory>
#include <vector>

#include "rosto/synth/image.hpp"

namespace rosto::photo_builder {

inline constexpr int kLandmarks = 68;

struct FaceLandmarks {
    double left = 0, top = 0, width = 0, height = 0;  // the detector's box
    std::array<synth::Point2, kLandmarks> points;     // image pixels
};

// Where Debian's libdlib-data puts the model.
inline const std::filesystem::path kDefaultModel =
    "/usr/share/dlib/shape_predictor_68_face_landmarks.dat";

class LandmarkDetector {
  public:
    // Loads the model (about a second); core::InputError naming the file if it is missing or
    // not a shape predictor.
    explicit LandmarkDetector(const std::filesystem::path& model = kDefaultModel);
    ~LandmarkDetector();
    LandmarkDetector(const LandmarkDetector&) = delete;
    LandmarkDetector& operator=(const LandmarkDetector&) = delete;

    // Every face found, the largest first. Small photos are searched at twice their size (the
    // detector's window is 80 px); large ones at no more than 1600 px, the points then placed on
    // the full-size photo. Safe to call from several threads at once.
    std::vector<FaceLandmarks> detect(const synth::RgbaImage& photo) const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// dlib's 68 points by name (iBUG 300-W's order); left and right as seen on the photo.
namespace dlib68 {
inline constexpr int kJawLeftCheek = 2, kChinLeft = 7, kChin = 8, kJawRightCheek = 14;
inline constexpr int kNoseTip = 30, kNostrilLeft = 31, kNoseBase = 33, kNostrilRight = 35;
inline constexpr int kEyeOuterLeft = 36, kEyeOuterRight = 45;
inline constexpr int kMouthLeft = 48, kUpperLipTop = 51, kMouthRight = 54, kLowerLipBottom = 57;
// the inner lips: the corners, then the upper lip's three points left to right over the lower
// lip's three right to left (61 over 67, 62 over 66, 63 over 65)
inline constexpr int kInnerLeft = 60, kInnerUpper[3] = {61, 62, 63}, kInnerRight = 64;
inline constexpr int kInnerLower[3] = {67, 66, 65};
}  // namespace dlib68

// How far from frontal a face may be, in degrees of yaw or roll: a session's photo (each is
// registered to the base, which corrects a small turn); a portrait, warned of from the first
// and refused beyond the second (one photo is warped into every viseme, and the warp shows a
// turn); the drawn presenter's own pictures, which are drawn frontal.
inline constexpr double kFrontalSessionDegrees = 10;
inline constexpr double kFrontalPortraitWarningDegrees = 8;
inline constexpr double kFrontalPortraitErrorDegrees = 15;
inline constexpr double kFrontalDrawingDegrees = 5;

// How far a face is from frontal, estimated from its landmarks alone (no 3-D model): roll is the
// tilt of the line between the eye centres (positive: the head leans to its left, clockwise on
// the photo); yaw compares the nose tip's distances to the two sides of the jaw (positive: the
// face turned towards the photo's right), as asin of their normalised difference — a rough
// estimate, good for telling a frontal photo from one turned by 10° or more.
struct FacePose {
    double yawDegrees = 0;
    double rollDegrees = 0;
    bool frontal(double limitDegrees = kFrontalSessionDegrees) const;
};
FacePose estimatePose(const FaceLandmarks& face);

}  // namespace rosto::photo_builder
