// The adult values: Farkas LG et al., "International anthropometric study of facial morphology
// in various ethnic groups/races" (J Craniofac Surg 16(4), 2005) and the neoclassical canons
// (the eye as wide as the space between the eyes, the nose as wide as that space, the face in
// equal thirds); the mouth 1.5 noses wide and the lower lip to the chin twice subnasale to the
// mouth, as measured on adults. Distances are between points, heights along the image's y.

#include "rosto/photo_builder/face_proportions.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rosto::photo_builder {

double Proportion::departure() const {
    return adult > 0 ? std::abs(value / adult - 1) : 0;
}

bool Proportion::withinAdultRange(double margin) const {
    return value >= std::min(adult, realPhotos) * (1 - margin) &&
           value <= std::max(adult, realPhotos) * (1 + margin);
}

bool Proportion::usesTheEyes() const {
    return points.find("40-43") != std::string::npos;
}

std::vector<Proportion> faceProportions(const FaceLandmarks& face) {
    const auto at = [&](int point) { return face.points[static_cast<size_t>(point - 1)]; };
    const auto distance = [&](int a, int b) {
        return std::hypot(at(a).x - at(b).x, at(a).y - at(b).y);
    };
    const auto ratio = [](double a, double b) { return b > 0 ? a / b : 0; };
    const double intercanthal = distance(40, 43);
    const double nose = distance(32, 36);
    const double brows = (at(20).y + at(25).y) / 2;  // the brows' highest points
    const double subnasale = at(34).y;
    const double chin = at(9).y;
    // realPhotos: the mean of dlib on the frontal adult photos at hand (yaw and roll within
    // 10 degrees): tests' luciano.png, and Debian's dlib examples 2008_002470.jpg and
    // Tom_Cruise_avp_2014_4.jpg (docs/presenter-proportions.md has each).
    return {
        {"eye fissure / intercanthal width", "37-40 / 40-43", ratio(distance(37, 40), intercanthal),
         1.0, 0.66},
        {"nose width / intercanthal width", "32-36 / 40-43", ratio(nose, intercanthal), 1.05, 0.83},
        {"mouth width / nose width", "49-55 / 32-36", ratio(distance(49, 55), nose), 1.5, 1.88},
        {"lower face / middle face", "34-9 / brows 20,25-34",
         ratio(chin - subnasale, subnasale - brows), 1.0, 0.95},
        {"lower lip to chin / subnasale to mouth", "58-9 / 34-63",
         ratio(chin - at(58).y, at(63).y - subnasale), 2.0, 2.38},
    };
}

namespace {

synth::RgbaImage withPasted(synth::RgbaImage face, const synth::RgbaImage& part, int x0, int y0) {
    for (int y = 0; y < part.height && y0 + y < face.height; ++y) {
        for (int x = 0; x < part.width && x0 + x < face.width; ++x) {
            if (x0 + x < 0 || y0 + y < 0) {
                continue;
            }
            const uint8_t* from = part.at(x, y);
            std::copy(from, from + 3,
                      face.at(x0 + x, y0 + y));  // a key image's alpha is its opening
        }
    }
    return face;
}

}  // namespace

BaseFaces facesOf(const synth::ImageBase& base) {
    BaseFaces faces;
    faces.rest = base.face;
    faces.eyesClosed = base.eyesClosed.width > 0
                           ? withPasted(base.face, base.eyesClosed, base.eyesX, base.eyesY)
                           : base.face;
    for (const synth::MouthImage& m : base.mouths) {
        faces.visemes.push_back(withPasted(base.face, m.image, base.cropX, base.cropY));
    }
    return faces;
}

FaceReading readFace(const LandmarkDetector& detector, const synth::RgbaImage& picture) {
    const std::vector<FaceLandmarks> found = detector.detect(picture);
    FaceReading r;
    r.faces = found.size();
    if (!found.empty()) {
        r.pose = estimatePose(found.front());
        r.proportions = faceProportions(found.front());
    }
    return r;
}

std::string proportionLine(const Proportion& p) {
    char line[200];
    std::snprintf(line, sizeof line, "%s (%s): %.2f, adult %.2f (%+.0f %%), real photos %.2f",
                  p.name.c_str(), p.points.c_str(), p.value, p.adult, 100 * (p.value / p.adult - 1),
                  p.realPhotos);
    return line;
}

}  // namespace rosto::photo_builder
