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

// How far a face is from frontal, estimated from its landmarks alone (no 3-D model): roll is the
// tilt of the line between the eye centres (positive: the head leans to its left, clockwise on
// the photo); yaw compares the nose tip's distances to the two sides of the jaw (positive: the
// face turned towards the photo's right), as asin of their normalised difference — a rough
// estimate, good for telling a frontal photo from one turned by 10° or more.
struct FacePose {
    double yawDegrees = 0;
    double rollDegrees = 0;
    bool frontal(double limitDegrees = 10) const;
};
FacePose estimatePose(const FaceLandmarks& face);

}  // namespace rosto::photo_builder
