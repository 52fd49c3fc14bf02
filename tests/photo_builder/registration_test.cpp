// Registration on a real face: the test portrait moved by a known similarity (shifted, rotated,
// scaled) must register back onto the original, checked against that known transform, not
// against the detector.

#include "rosto/photo_builder/registration.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "rosto/ui/photo.hpp"
#include "support/face_photos.hpp"

namespace rosto::photo_builder {
namespace {

TEST(Registration, AMovedPortraitRegistersBackWithinAPixel) {
    const LandmarkDetector detector;
    const synth::RgbaImage original = ui::loadPhoto(test::testFace("luciano.png")).image;
    const auto baseFaces = detector.detect(original);
    ASSERT_EQ(baseFaces.size(), 1u);
    for (const test::Similarity t :
         {test::Similarity{6, 1.15, 13.4, -7.7}, test::Similarity{-4, 0.9, -20.2, 11.5},
          test::Similarity{0, 1.0, 30.5, 25.25}}) {
        const synth::RgbaImage moved = test::transformed(original, t, 460, 460);
        const auto movedFaces = detector.detect(moved);
        ASSERT_EQ(movedFaces.size(), 1u);
        const auto r = registerOnto(baseFaces[0].points, movedFaces[0].points);
        ASSERT_TRUE(r.has_value());
        double worst = 0;
        for (const int i : referencePointIndices()) {
            const synth::Point2 b = baseFaces[0].points[static_cast<size_t>(i)];
            const synth::Point2 expected = t(b);
            const synth::Point2 got = r->toPhoto(b);
            worst = std::max(worst, std::hypot(got.x - expected.x, got.y - expected.y));
        }
        std::cout << "[ figures  ] rotated " << t.degrees << "°, scaled " << t.scale
                  << ": worst error at the reference points " << worst << " px; residual mean "
                  << r->residualMeanPx << " max " << r->residualMaxPx << " px\n";
        EXPECT_LT(worst, 1.0);
        EXPECT_LT(r->residualMaxPx, 3.0);
    }
}

TEST(Registration, RefusesDegeneratePoints) {
    Landmarks flat{};
    for (size_t i = 0; i < flat.size(); ++i) {
        flat[i] = {static_cast<double>(i), 0};  // all on one line
    }
    Landmarks base{};
    for (size_t i = 0; i < base.size(); ++i) {
        base[i] = {static_cast<double>(i % 9) * 10, static_cast<double>(i / 9) * 10};
    }
    EXPECT_FALSE(registerOnto(base, flat).has_value());
}

}  // namespace
}  // namespace rosto::photo_builder
