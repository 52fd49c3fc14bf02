#include "rosto/synth/mask.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rosto::synth {
namespace {

// Concentric squares: inner half-side 10, outer half-side 20, centred at (30, 30).
const Contour kInner = {{20, 20}, {40, 20}, {40, 40}, {20, 40}};
const Contour kOuter = {{10, 10}, {50, 10}, {50, 50}, {10, 50}};

TEST(Mask, AgreesWithTheFormulaOnASyntheticContourPair) {
    EXPECT_DOUBLE_EQ(maskAlpha(kInner, kOuter, {30, 30}), 1);  // inside CI
    EXPECT_DOUBLE_EQ(maskAlpha(kInner, kOuter, {55, 30}), 0);  // outside CE
    EXPECT_DOUBLE_EQ(maskAlpha(kInner, kOuter, {5, 5}), 0);
    // On the horizontal axis between the contours: dist(CE) = 50 - x, dist(CI) = x - 40
    for (double x = 41; x < 50; x += 1) {
        EXPECT_NEAR(maskAlpha(kInner, kOuter, {x, 30}), (50 - x) / ((50 - x) + (x - 40)), 1e-12)
            << x;
    }
    // Near a corner the nearest point of CI is its vertex (40, 40)
    const Point2 p{45, 47};
    const double toInner = std::hypot(5, 7);
    const double toOuter = 3;
    EXPECT_NEAR(maskAlpha(kInner, kOuter, p), toOuter / (toOuter + toInner), 1e-12);
}

TEST(Mask, BuildMaskQuantisesToGrey) {
    const GreyImage m = buildMask(60, 60, kInner, kOuter);
    EXPECT_EQ(m.at(30, 30), 255);
    EXPECT_EQ(m.at(0, 0), 0);
    EXPECT_EQ(m.at(45, 30), 128);  // α = 0.5 → round(127.5)
    EXPECT_EQ(m.at(48, 30), static_cast<int>(std::lround(0.2 * 255)));
}

TEST(Mask, DistanceAndInsideHelpers) {
    EXPECT_TRUE(insideContour(kInner, {21, 39}));
    EXPECT_FALSE(insideContour(kInner, {41, 30}));
    EXPECT_DOUBLE_EQ(distanceToContour(kInner, {30, 30}), 10);
    EXPECT_DOUBLE_EQ(distanceToContour(kInner, {43, 44}), 5);
}

}  // namespace
}  // namespace rosto::synth
