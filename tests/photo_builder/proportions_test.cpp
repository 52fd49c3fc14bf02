// Face proportions from landmarks, and dlib on the built-in presenter: one frontal face on every
// picture of it.

#include "rosto/photo_builder/face_proportions.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include "support/tables.hpp"

namespace rosto::photo_builder {
namespace {

// Points placed by hand where the ratios are known: each one is read from the points it names.
TEST(FaceProportions, EachRatioIsReadFromThePointsItNames) {
    FaceLandmarks f;
    const auto put = [&](int point, double x, double y) {
        f.points[static_cast<size_t>(point - 1)] = {x, y};
    };
    put(37, 100, 200);
    put(40, 160, 200);  // eye 60
    put(43, 200, 200);  // intercanthal 40
    put(32, 170, 300);
    put(36, 214, 300);  // nose 44
    put(49, 150, 350);
    put(55, 216, 350);  // mouth 66
    put(20, 130, 150);
    put(25, 230, 170);  // brows at 160
    put(34, 192, 290);  // subnasale: middle 130
    put(9, 192, 420);   // chin: lower 130
    put(63, 192, 330);  // subnasale to mouth 40
    put(58, 192, 348);  // lower lip to chin 72
    const std::vector<Proportion> p = faceProportions(f);
    ASSERT_EQ(p.size(), 5u);
    EXPECT_DOUBLE_EQ(p[0].value, 60.0 / 40);
    EXPECT_DOUBLE_EQ(p[1].value, 44.0 / 40);
    EXPECT_DOUBLE_EQ(p[2].value, 66.0 / 44);
    EXPECT_DOUBLE_EQ(p[3].value, 1.0);
    EXPECT_DOUBLE_EQ(p[4].value, 72.0 / 40);
    EXPECT_NEAR(p[0].departure(), 0.5, 1e-12);
    EXPECT_EQ(proportionLine(p[4]),
              "lower lip to chin / subnasale to mouth (58-9 / 34-63): 1.80, adult 2.00 (-10 %), "
              "real photos 2.38");
}

// dlib reads the presenter the build drew as one frontal face, at rest, with its eyes closed
// and at every viseme: what the proportions are measured on, and what a photo session's checks
// would ask of a person.
TEST(PresenterProportions, DlibFindsOneFrontalFaceInEveryPictureOfThePresenter) {
    const synth::ImageBase base =
        synth::loadImageBase(ROSTO_BUILT_PRESENTER_DIR, test::shippedTables());
    const LandmarkDetector detector;
    const BaseFaces faces = facesOf(base);
    ASSERT_EQ(faces.visemes.size(), 34u);
    std::vector<std::pair<std::string, const synth::RgbaImage*>> pictures = {
        {"rest", &faces.rest}, {"eyes closed", &faces.eyesClosed}};
    for (size_t v = 0; v < faces.visemes.size(); ++v) {
        pictures.push_back({"viseme " + std::to_string(v), &faces.visemes[v]});
    }
    for (const auto& [name, picture] : pictures) {
        const FaceReading r = readFace(detector, *picture);
        EXPECT_EQ(r.faces, 1u) << name;
        EXPECT_TRUE(r.pose.frontal(5))
            << name << ": yaw " << r.pose.yawDegrees << ", roll " << r.pose.rollDegrees;
        EXPECT_EQ(r.proportions.size(), r.faces > 0 ? 5u : 0u) << name;
    }
}

}  // namespace
}  // namespace rosto::photo_builder
