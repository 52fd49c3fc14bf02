#include "rosto/synth/gaze.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rosto::synth {
namespace {

constexpr uint8_t kSkin[4] = {224, 172, 140, 255};

void paint(RgbaImage& image, int x, int y, const uint8_t (&rgba)[4]) {
    std::copy_n(rgba, 4, image.at(x, y));
}

// A face with two eyes drawn at (105, 190) and (195, 190): an opening 40 x 18 pixels, white, with
// a brown iris of radius 7 (its pupil black) in the middle; the closed eyes are skin.
ImageBase faceWithOpenEyes() {
    ImageBase base;
    base.face = RgbaImage(300, 400);
    for (int y = 0; y < base.face.height; ++y) {
        for (int x = 0; x < base.face.width; ++x) {
            paint(base.face, x, y, kSkin);
            for (const double cx : {105.0, 195.0}) {
                const double ex = (x - cx) / 20, ey = (y - 190.0) / 9;
                const double r = std::hypot(x - cx, y - 190.0);
                if (ex * ex + ey * ey <= 1) {
                    paint(base.face, x, y, {250, 250, 250, 255});
                    if (r <= 7) {
                        paint(base.face, x, y, {110, 70, 40, 255});
                    }
                    if (r <= 3) {
                        paint(base.face, x, y, {10, 10, 10, 255});
                    }
                }
            }
        }
    }
    base.eyesClosed = RgbaImage(150, 50);
    base.eyesX = 75, base.eyesY = 165;
    for (int y = 0; y < base.eyesClosed.height; ++y) {
        for (int x = 0; x < base.eyesClosed.width; ++x) {
            paint(base.eyesClosed, x, y, kSkin);
        }
    }
    return base;
}

// The centre of the iris's dark pixels near (cx, 190).
Point2 irisOf(const RgbaImage& frame, double cx) {
    double sx = 0, sy = 0, n = 0;
    for (int y = 170; y < 210; ++y) {
        for (int x = static_cast<int>(cx) - 25; x < static_cast<int>(cx) + 25; ++x) {
            if (frame.at(x, y)[0] < 160) {
                sx += x, sy += y, ++n;
            }
        }
    }
    return n > 0 ? Point2{sx / n, sy / n} : Point2{-1, -1};
}

TEST(EyeMap, FindsEachOpeningWhereTheClosedEyesDiffer) {
    const EyeMap map = EyeMap::of(faceWithOpenEyes());
    ASSERT_EQ(map.openings().size(), 2u);
    EXPECT_NEAR(map.openings()[0].centre.x, 105, 1);
    EXPECT_NEAR(map.openings()[1].centre.x, 195, 1);
    EXPECT_NEAR(map.openings()[0].centre.y, 190, 1);
    EXPECT_NEAR(map.openings()[0].width, 41, 3);
    EXPECT_NEAR(map.openings()[0].height, 19, 2);

    ImageBase noEyes = faceWithOpenEyes();
    noEyes.eyesClosed = {};
    EXPECT_TRUE(EyeMap::of(noEyes).empty()) << "no closed eyes: no opening is known";
    ImageBase alike = faceWithOpenEyes();
    for (int y = 0; y < alike.eyesClosed.height; ++y) {
        std::copy_n(alike.face.at(75, 165 + y), alike.eyesClosed.width * 4,
                    alike.eyesClosed.at(0, y));
    }
    EXPECT_TRUE(EyeMap::of(alike).empty()) << "closed eyes the same as the open ones";
}

// The iris moves by the whole shift; the corners and the lids' edges stay, the brows too.
TEST(EyeMap, MovesTheIrisNotTheCornersNorTheLids) {
    const ImageBase base = faceWithOpenEyes();
    const EyeMap map = EyeMap::of(base);
    ASSERT_FALSE(map.empty());
    const double unit = map.openings()[0].width;
    const Gaze aside{0.1, 0};
    EXPECT_NEAR(map.moved({105, 190}, aside).x, 105 + 0.1 * unit, 0.05 * unit);
    EXPECT_NEAR(map.moved({85, 190}, aside).x, 85, 0.3) << "the outer corner";
    EXPECT_NEAR(map.moved({105, 181}, aside).x, 105, 0.5) << "the upper lid's edge";
    EXPECT_NEAR(map.moved({105, 150}, aside).x, 105, 1e-9) << "the brow";
    const Gaze down{0, 0.08};
    EXPECT_NEAR(map.moved({105, 190}, down).y, 190 + 0.08 * unit, 0.05 * unit);
    const double lid = map.moved({105, 181}, down).y - 181;
    EXPECT_GT(lid, 0.2 * 0.08 * unit) << "the lid follows the eye down";
    EXPECT_LT(lid, 0.08 * unit) << "less than the eye";
    EXPECT_NEAR(map.moved({105, 150}, down).y, 150, 0.05) << "the brow stays";
    const Point2 far = map.moved({105, 190}, {5, -5});
    EXPECT_LE(far.x - 105, kGazeMaxX * unit + 1e-9) << "held to the bounds";
    EXPECT_GE(far.y - 190, -kGazeMaxY * unit - 1e-9);
}

TEST(EyeMap, TurnsTheEyesOfAFrameInPlace) {
    const ImageBase base = faceWithOpenEyes();
    const EyeMap map = EyeMap::of(base);
    const double unit = map.openings()[0].width;
    RgbaImage frame = base.face;
    map.turn(frame, {});
    EXPECT_EQ(frame.pixels, base.face.pixels) << "ahead: byte for byte";

    map.turn(frame, {0.1, 0});
    for (const double cx : {105.0, 195.0}) {
        const Point2 before = irisOf(base.face, cx), after = irisOf(frame, cx);
        EXPECT_NEAR(after.x - before.x, 0.1 * unit, 0.25 * 0.1 * unit) << cx;
        EXPECT_NEAR(after.y, before.y, 0.5) << cx;
    }
    // beyond the openings nothing changes: the corners' skin, the region's border, the rest
    for (const auto& [x, y] : {std::pair{75, 165}, std::pair{80, 190}, std::pair{150, 190},
                               std::pair{105, 175}, std::pair{10, 10}, std::pair{224, 214}}) {
        EXPECT_TRUE(std::equal(frame.at(x, y), frame.at(x, y) + 4, base.face.at(x, y)))
            << x << "," << y;
    }
    RgbaImage down = base.face;
    map.turn(down, {0, 0.08});
    EXPECT_NEAR(irisOf(down, 105).y - irisOf(base.face, 105).y, 0.08 * unit, 0.3 * 0.08 * unit);
    RgbaImage small(50, 50);
    const RgbaImage smallBefore = small;
    map.turn(small, {0.1, 0});
    EXPECT_EQ(small.pixels, smallBefore.pixels) << "a frame the region does not fit in: untouched";
}

// Fixations held 0.6-2.4 s on the customer's eyes and mouth, saccades of 40 ms between them,
// always within the bounds, the same for the same seed.
TEST(GazePath, FixationsJoinedBySaccadesWithinBounds) {
    GazePath path, again;
    Gaze previous = path.at(0);
    double movingSince = -1, lastSaccade = 0;
    int saccades = 0;
    for (double t = 0.001; t < 60; t += 0.001) {
        const Gaze g = path.at(t);
        const Gaze same = again.at(t);
        ASSERT_EQ(g.x, same.x);
        ASSERT_EQ(g.y, same.y);
        ASSERT_LE(std::abs(g.x), 0.03) << "on the customer's face, at " << t;
        ASSERT_LE(std::abs(g.y), 0.045) << t;
        const bool moving = g.x != previous.x || g.y != previous.y;
        if (moving && movingSince < 0) {
            movingSince = t;
            if (saccades > 0) {
                EXPECT_GE(t - lastSaccade, GazePath::kMinFixationS - 0.002) << t;
                EXPECT_LE(t - lastSaccade, GazePath::kMaxFixationS + 0.002) << t;
            }
            lastSaccade = t;
            ++saccades;
        }
        if (!moving && movingSince >= 0) {
            EXPECT_LE(t - movingSince, GazePath::kSaccadeS + 0.002) << t;
            movingSince = -1;
        }
        previous = g;
    }
    EXPECT_GE(saccades, 60 / GazePath::kMaxFixationS);
    EXPECT_LE(saccades, 60 / GazePath::kMinFixationS + 1);
}

// Options appear below and to the right: the eyes go there a moment later, and come back.
TEST(GazePath, GlancesTowardWhatAppearsAndBack) {
    GazePath path;
    path.at(3);
    path.glance({1, 2}, 3);
    const Gaze waiting = path.at(3 + GazePath::kGlanceLatencyS - 0.01);
    EXPECT_LE(waiting.y, 0.045) << "not before the latency";
    const Gaze there = path.at(3 + GazePath::kGlanceLatencyS + GazePath::kSaccadeS + 0.01);
    EXPECT_GT(there.x, 0.02);
    EXPECT_GT(there.y, 0.05) << "down toward the panel";
    EXPECT_NEAR(there.y / there.x, 2 * kGazeMaxY / kGazeMaxX, 0.3) << "in its direction";
    const Gaze held = path.at(3 + GazePath::kGlanceLatencyS + GazePath::kGlanceHoldS - 0.01);
    EXPECT_EQ(held.x, there.x) << "held there";
    const Gaze back =
        path.at(3 + GazePath::kGlanceLatencyS + GazePath::kGlanceHoldS + GazePath::kSaccadeS);
    EXPECT_LE(std::abs(back.x), 0.03);
    EXPECT_LE(std::abs(back.y), 0.045) << "back on the customer";
    // another glance while one holds the eyes (late in its hold, so that a fixation falls due
    // under it): they travel there, never jumping
    double widestStep = 0;
    Gaze last = path.at(5);
    for (int trial = 0; trial < 20; ++trial) {
        const double start = 5 + 3 * trial;
        path.glance({1, 0}, start);
        bool again = false;
        for (double t = start + 0.001; t < start + 3; t += 0.001) {
            if (!again && t >= start + GazePath::kGlanceLatencyS + GazePath::kGlanceHoldS - 0.05) {
                path.glance({-1, 0}, t);
                again = true;
            }
            const Gaze g = path.at(t);
            widestStep = std::max(widestStep, std::hypot(g.x - last.x, g.y - last.y));
            last = g;
        }
    }
    EXPECT_LT(widestStep, 0.02) << "a saccade, not a jump";
    path.glance({0, 0}, 100);
    path.glance({std::nan(""), 1}, 100);
    EXPECT_LE(std::abs(path.at(100.5).y), 0.045) << "no direction: no glance";
    EXPECT_LE(std::abs(path.at(1e12).x), kGazeMaxX) << "a clock far ahead";
}

}  // namespace
}  // namespace rosto::synth
