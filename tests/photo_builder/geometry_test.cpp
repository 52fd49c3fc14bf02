// The photo builder's geometry and pixel work, on synthetic points and pixels (no detector).

#include <gtest/gtest.h>

#include <cmath>
#include <random>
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

// The smile photo's corners out and up and its lower lids up, in eye distances (centre to
// centre); a face whose corners did not rise gives no smile.
TEST(FaceGeometry, ASmileIsMeasuredInEyeDistances) {
    const Landmarks neutral = faceWithEyes(0.3, 0.3);
    // the unit is the eyes' centres' distance (an expression's), not the corners' (130 here)
    ASSERT_NEAR(geometry::eyeCentresApart(neutral), 100, 1e-9);
    const double iod = 100;
    Landmarks smiling = neutral;
    smiling[48].x -= 0.05 * iod, smiling[54].x += 0.05 * iod;
    smiling[48].y -= 0.07 * iod, smiling[54].y -= 0.05 * iod;
    for (const size_t lid : {40, 41, 46, 47}) {
        smiling[lid].y -= 0.02 * iod;
    }
    const auto smile = geometry::smileOf(neutral, smiling);
    ASSERT_TRUE(smile.has_value());
    EXPECT_NEAR(smile->out, 0.05, 1e-9);
    EXPECT_NEAR(smile->up, 0.06, 1e-9) << "the mean of both corners";
    EXPECT_NEAR(smile->lids, 0.02, 1e-9);
    EXPECT_FALSE(geometry::smileOf(neutral, neutral).has_value()) << "no rise, no smile";
    Landmarks grin = smiling;
    grin[48].y -= iod, grin[54].y -= iod;
    EXPECT_EQ(geometry::smileOf(neutral, grin)->up, synth::kMaxSmileShift) << "held";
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

// The inner lips (iBUG 61-68) of a mouth `open` px open at the centre, corners at x 100 and 140.
Landmarks faceWithMouthOpen(double open) {
    Landmarks f = faceWithEyes(0.3, 0.3);
    f[60] = {100, 300};
    f[64] = {140, 300};
    const double xs[3] = {110, 120, 130}, shape[3] = {0.7, 1, 0.7};
    for (size_t i = 0; i < 3; ++i) {
        f[61 + i] = {xs[i], 300 - open / 2 * shape[i]};  // upper, left to right
        f[67 - i] = {xs[i], 300 + open / 2 * shape[i]};  // lower, right to left from 65
    }
    return f;
}

TEST(FaceGeometry, TheOpeningIsASmoothCurveThroughTheInnerLips) {
    const Landmarks f = faceWithMouthOpen(12);
    const synth::Contour c = geometry::innerLipContour(f);
    ASSERT_EQ(c.size(), 64u);
    for (size_t i = 0; i < 8; ++i) {
        EXPECT_NEAR(c[i * 8].x, f[60 + i].x, 1e-9) << "through landmark " << 61 + i;
        EXPECT_NEAR(c[i * 8].y, f[60 + i].y, 1e-9) << "through landmark " << 61 + i;
    }
    // half-way between iBUG 62 and 63 (upper, x 115) the curve bulges above the straight chord
    const synth::Point2 mid = c[12];
    EXPECT_NEAR(mid.x, 115, 0.5);
    EXPECT_LT(mid.y, (f[61].y + f[62].y) / 2 - 0.1);
}

TEST(PhotoOps, AnOpeningMarksTheShareOfEachPixelItCovers) {
    synth::RgbaImage image(30, 30);
    image.makeOpaque();
    // pixel centres are at whole numbers: x = 10 is half inside
    ops::markOpening(image, {{10, 10}, {20, 10}, {20, 20}, {10, 20}});
    EXPECT_EQ(image.at(15, 15)[3], 0);
    EXPECT_EQ(image.at(10, 15)[3], 127);
    EXPECT_EQ(image.at(10, 10)[3], 191) << "a quarter covered";
    EXPECT_EQ(image.at(9, 15)[3], 255);
    EXPECT_EQ(image.at(21, 21)[3], 255);
    EXPECT_EQ(image.at(15, 15)[0], 0) << "colour untouched";

    // a closed mouth: the inner lips meet, nothing is marked
    synth::RgbaImage closed(200, 400);
    closed.makeOpaque();
    ops::markOpening(closed, geometry::innerLipContour(faceWithMouthOpen(0)));
    for (size_t i = 3; i < closed.pixels.size(); i += 4) {
        ASSERT_EQ(closed.pixels[i], 255) << "pixel " << i / 4;
    }
    // open: the middle is marked, the lips are not
    ops::markOpening(closed, geometry::innerLipContour(faceWithMouthOpen(12)));
    EXPECT_EQ(closed.at(120, 300)[3], 0);
    EXPECT_EQ(closed.at(120, 293)[3], 255);
    EXPECT_EQ(closed.at(96, 300)[3], 255);

    // points off the image, or far off (a hostile hand-points file), write nothing outside it
    synth::RgbaImage small(8, 8);
    small.makeOpaque();
    ops::markOpening(small, {{-5, -5}, {1e300, -5}, {1e300, 1e300}, {-5, 1e300}});
    EXPECT_EQ(small.at(7, 7)[3], 0);
    // any outline, even a self-crossing one: each pixel's share as synth::insideContour counts
    // its 4×4 samples
    std::mt19937 random(3);
    std::uniform_real_distribution<double> coordinate(-3.0, 43.0);
    for (int shape = 0; shape < 20; ++shape) {
        synth::Contour star;
        for (int k = 0; k < 3 + shape % 9; ++k) {
            star.push_back({coordinate(random), coordinate(random)});
        }
        synth::RgbaImage marked(40, 40);
        marked.makeOpaque();
        ops::markOpening(marked, star);
        for (int y = 0; y < 40; ++y) {
            for (int x = 0; x < 40; ++x) {
                int inside = 0;
                for (int sy = 0; sy < 4; ++sy) {
                    for (int sx = 0; sx < 4; ++sx) {
                        inside += synth::insideContour(
                            star, {x - 0.375 + 0.25 * sx, y - 0.375 + 0.25 * sy});
                    }
                }
                ASSERT_EQ(marked.at(x, y)[3], 255 - (255 * inside + 8) / 16)
                    << "shape " << shape << " at (" << x << ", " << y << ")";
            }
        }
    }

    synth::RgbaImage untouched(8, 8);
    untouched.makeOpaque();
    ops::markOpening(untouched, {{-50, -50}, {-40, -50}, {-40, -40}});
    EXPECT_EQ(untouched.at(0, 0)[3], 255);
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
