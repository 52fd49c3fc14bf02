// The photo builder's geometry and pixel work, on synthetic points and pixels (no detector).

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "face_geometry.hpp"
#include "photo_ops.hpp"
#include "rosto/photo_builder/registration.hpp"

namespace rosto::photo_builder {
namespace {

// A face's 68 points on a grid, with eyes (points 36-41 and 42-47) of a given opening: corners
// 30 px apart, lids `open` x 30 px apart.
Landmarks faceWithEyes(double leftOpen, double rightOpen) {
    Landmarks f{};
    for (size_t i = 0; i < f.size(); ++i) {
        f[i] = {static_cast<double>(i % 9) * 40 + 20, static_cast<double>(i / 9) * 40 + 20};
    }
    const auto eye = [&](size_t e, double cx, double open) {
        f[e] = {cx - 15, 200};
        f[e + 3] = {cx + 15, 200};
        f[e + 1] = {cx - 5, 200 - 15 * open};
        f[e + 2] = {cx + 5, 200 - 15 * open};
        f[e + 4] = {cx + 5, 200 + 15 * open};
        f[e + 5] = {cx - 5, 200 + 15 * open};
    };
    eye(36, 150, leftOpen);
    eye(42, 250, rightOpen);
    return f;
}

TEST(FaceGeometry, EyeOpeningIsTheMeanOfBothEyes) {
    EXPECT_NEAR(geometry::eyeOpening(faceWithEyes(0.3, 0.3)), 0.3, 1e-9);
    EXPECT_NEAR(geometry::eyeOpening(faceWithEyes(0.3, 0.0)), 0.15, 1e-9) << "a wink is half";
    EXPECT_NEAR(geometry::eyeOpening(faceWithEyes(0.0, 0.3)), 0.15, 1e-9);
}

TEST(FaceGeometry, TheCropsBorderAnchorsAreMirrorImages) {
    const auto a = geometry::borderAnchors(261, 201);
    ASSERT_EQ(a.size() % 2, 0u);
    for (size_t i = 0; i < a.size(); i += 2) {
        EXPECT_DOUBLE_EQ(a[i].x, 0);
        EXPECT_DOUBLE_EQ(a[i + 1].x, 260);
        EXPECT_DOUBLE_EQ(a[i].y, a[i + 1].y) << "left and right at one height";
        EXPECT_GE(a[i].y, 0);
        EXPECT_LE(a[i].y, 200);
    }
}

TEST(PhotoOps, ShrinkRoundsEachBlocksMeanToTheNearest) {
    synth::RgbaImage image(4, 2);
    for (int y = 0; y < 2; ++y) {
        for (int x = 0; x < 4; ++x) {
            uint8_t* p = image.at(x, y);
            // block 0: one pixel of 1 among four (mean 0.25 -> 0); block 1: three of 3 (2.25 -> 2)
            p[0] = (x == 1 && y == 1) ? 1 : 0;
            p[1] = x >= 2 ? ((x == 2 && y == 0) ? 0 : 3) : 0;
            p[2] = 200;
            p[3] = 255;
        }
    }
    const synth::RgbaImage small = ops::shrink(image, 2);
    ASSERT_EQ(small.width, 2);
    ASSERT_EQ(small.height, 1);
    EXPECT_EQ(small.at(0, 0)[0], 0);
    EXPECT_EQ(small.at(1, 0)[1], 2);
    EXPECT_EQ(small.at(0, 0)[2], 200);
    EXPECT_EQ(small.at(1, 0)[3], 255);
}

TEST(Registration, ReferencePointsAreDistinctAndNeverTheLipsOrJaw) {
    const auto& indices = referencePointIndices();
    EXPECT_EQ(std::set<int>(indices.begin(), indices.end()).size(), indices.size());
    EXPECT_GE(indices.size(), 8u);
    for (const int i : indices) {
        EXPECT_TRUE((i >= 27 && i <= 47)) << i << " moves in speech";
    }
}

// The residual reported is what the fitted warp still misses at the reference points.
TEST(Registration, TheResidualIsWhatTheWarpMissesAtTheReferencePoints) {
    const Landmarks base = faceWithEyes(0.3, 0.3);
    Landmarks photo = base;
    for (auto& p : photo) {
        p = {p.x * 1.1 + 7, p.y * 1.1 - 3};
    }
    photo[30].x += 6;  // the nose tip detected 6 px off
    const auto r = registerOnto(base, photo);
    ASSERT_TRUE(r.has_value());
    double worst = 0, sum = 0;
    for (const int i : referencePointIndices()) {
        const synth::Point2 q = r->toBase(photo[static_cast<size_t>(i)]);
        const double e =
            std::hypot(q.x - base[static_cast<size_t>(i)].x, q.y - base[static_cast<size_t>(i)].y);
        worst = std::max(worst, e);
        sum += e;
    }
    EXPECT_GT(worst, 0.5) << "the smoothed warp does not bend to the stray point";
    EXPECT_NEAR(r->residualMaxPx, worst, 1e-9);
    EXPECT_NEAR(r->residualMeanPx, sum / static_cast<double>(referencePointIndices().size()), 1e-9);
}

}  // namespace
}  // namespace rosto::photo_builder
