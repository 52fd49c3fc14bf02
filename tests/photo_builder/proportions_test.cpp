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

// The span runs from the canons' value to the photos' whichever is larger, widened either way.
TEST(FaceProportions, TheAdultRangeRunsFromTheCanonsToThePhotosWithTheMargin) {
    Proportion p{"eye", "37-40 / 40-43", 0, 1.0, 0.66};
    for (const auto& [value, within] :
         std::vector<std::pair<double, bool>>{{0.66 * 0.9 - 0.001, false},
                                              {0.66 * 0.9 + 0.001, true},
                                              {0.8, true},
                                              {1.1 - 0.001, true},
                                              {1.1 + 0.001, false}}) {
        p.value = value;
        EXPECT_EQ(p.withinAdultRange(0.10), within) << value;
    }
    const Proportion reversed{"mouth", "49-55 / 32-36", 2.05, 1.5, 1.88};
    EXPECT_TRUE(reversed.withinAdultRange(0.10));
    EXPECT_FALSE(reversed.withinAdultRange(0.05));
    EXPECT_TRUE(p.usesTheEyes());
    EXPECT_FALSE(reversed.usesTheEyes());
}

// Ana is drawn within an adult's proportions: every ratio on her rest face, and those without an
// eye point on her face with its eyes closed (dlib guesses the corners of a closed lid), inside
// the span from the canons to the photos, 10 % either side (docs/presenter-proportions.md).
TEST(PresenterProportions, EveryRatioIsAnAdultsOnTheRestFaceAndWithTheEyesClosed) {
    const synth::ImageBase base =
        synth::loadImageBase(ROSTO_BUILT_PRESENTER_DIR, test::shippedTables());
    const LandmarkDetector detector;
    const BaseFaces faces = facesOf(base);
    const FaceReading rest = readFace(detector, faces.rest);
    const FaceReading closed = readFace(detector, faces.eyesClosed);
    ASSERT_EQ(rest.proportions.size(), 5u);
    ASSERT_EQ(closed.proportions.size(), 5u);
    for (const Proportion& p : rest.proportions) {
        EXPECT_TRUE(p.withinAdultRange(0.10)) << "rest face: " << proportionLine(p);
    }
    for (const Proportion& p : closed.proportions) {
        if (!p.usesTheEyes()) {
            EXPECT_TRUE(p.withinAdultRange(0.10)) << "eyes closed: " << proportionLine(p);
        }
    }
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
        EXPECT_TRUE(r.pose.frontal(photo_builder::kFrontalDrawingDegrees))
            << name << ": yaw " << r.pose.yawDegrees << ", roll " << r.pose.rollDegrees;
        EXPECT_EQ(r.proportions.size(), r.faces > 0 ? 5u : 0u) << name;
    }
}

}  // namespace
}  // namespace rosto::photo_builder
