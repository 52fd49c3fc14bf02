#pragma once

// How a face's proportions compare with an adult's, from its 68 landmarks: the ratios the
// neoclassical canons and Farkas' anthropometry give for adult faces, measured the same way on a
// drawn presenter and on a photo. Plain geometry, no dlib.

#include <string>
#include <vector>

#include "rosto/photo_builder/landmarks.hpp"
#include "rosto/synth/image_base.hpp"

namespace rosto::photo_builder {

struct Proportion {
    std::string name;    // what is compared, in words
    std::string points;  // how, in the iBUG 300-W points (1-68)
    double value = 0;    // this face's
    double adult = 0;    // an adult face's, by the canons and anthropometry (calipers)
    // dlib's reading of real adult photos, the same points measured the same way: its eye and
    // nose points are not the anthropometric ones (docs/presenter-proportions.md)
    double realPhotos = 0;
    double departure() const;  // |value / adult - 1|
    // Inside the span from the canons' value to the photos', widened by the margin each way: an
    // adult face as calipers read it and as dlib reads a photographed one.
    bool withinAdultRange(double margin) const;
    // Ratios with no eye point in them: dlib's eye corners on a closed lid are guesses.
    bool usesTheEyes() const;
};

// Eye fissure / intercanthal width, nose / intercanthal width, mouth / nose width, the lower face
// / the middle face (the thirds), lower lip to chin / subnasale to the mouth.
std::vector<Proportion> faceProportions(const FaceLandmarks& face);

// "eye fissure / intercanthal width (37-40 / 40-43): 0.69, adult 1.00 (-31 %), real photos 0.66"
std::string proportionLine(const Proportion& p);

// An image base's faces as whole pictures, for a detector: the rest face, the face with its eyes
// closed, and the face with each viseme's key image in its place.
struct BaseFaces {
    synth::RgbaImage rest, eyesClosed;
    std::vector<synth::RgbaImage> visemes;
};
BaseFaces facesOf(const synth::ImageBase& base);

// What dlib sees in one picture: how many faces, and the largest one's pose and proportions.
struct FaceReading {
    size_t faces = 0;
    FacePose pose;
    std::vector<Proportion> proportions;
};
FaceReading readFace(const LandmarkDetector& detector, const synth::RgbaImage& picture);

}  // namespace rosto::photo_builder
