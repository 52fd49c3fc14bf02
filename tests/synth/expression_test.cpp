#include "rosto/synth/expression.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "rosto/synth/viseme_track.hpp"
#include "support/synthetic_base.hpp"
#include "support/tables.hpp"

namespace rosto::synth {
namespace {

// The built-in presenter's layout, scaled down: a face with an eye region and the P1-P5 anchors.
ImageBase faceWithEyes() {
    ImageBase base = test::makeSyntheticBase(test::shippedTables(), {300, 400, 100, 230, 100, 90});
    base.eyesClosed = RgbaImage(150, 48);
    base.eyesX = 75, base.eyesY = 165;
    return base;
}

std::vector<Point2> anchorsOf(const ImageBase& base, const char* viseme) {
    return base.mouths[static_cast<size_t>(*test::shippedTables().findViseme(viseme))].anchors;
}

double widthUnder(const Expression& e, const FaceFeatures& f) {
    const Point2 r = expressed(e, f, f.rightCorner), l = expressed(e, f, f.leftCorner);
    return std::hypot(l.x - r.x, l.y - r.y);
}

// A smile lifts the mouth's corners and widens them; the viseme keeps its shape under it: a
// smiling [u] still rounds, narrower than a smiling [i1].
TEST(Expression, ASmilingURoundsNarrowerThanASmilingI) {
    const ImageBase base = faceWithEyes();
    const Expression smile{1, 0, 0};
    const FaceFeatures u = featuresOf(base, anchorsOf(base, "u"));
    const FaceFeatures i = featuresOf(base, anchorsOf(base, "i1"));
    ASSERT_LT(std::hypot(u.leftCorner.x - u.rightCorner.x, 0), i.leftCorner.x - i.rightCorner.x)
        << "the synthetic base's [u] is narrower than its [i1]";
    EXPECT_LT(widthUnder(smile, u), widthUnder(smile, i));
    EXPECT_GT(widthUnder(smile, i), i.leftCorner.x - i.rightCorner.x) << "the corners go out";
    EXPECT_LT(expressed(smile, i, i.leftCorner).y, i.leftCorner.y - 0.03 * i.unit) << "and up";
    EXPECT_LT(widthUnder(smile, u) - (u.leftCorner.x - u.rightCorner.x),
              widthUnder(smile, i) - (i.leftCorner.x - i.rightCorner.x))
        << "a rounded mouth widens less";
    // the lip-reading mode's share: the corners move a third as much, the lower lids as before
    const Expression reading{1, 0, 0, 0.35};
    const double lift = i.leftCorner.y - expressed(smile, i, i.leftCorner).y;
    EXPECT_NEAR(i.leftCorner.y - expressed(reading, i, i.leftCorner).y, 0.35 * lift, 0.1 * lift);
    const Point2 lid{i.eyes->second.x, i.eyes->second.y + 0.14 * i.unit};
    EXPECT_NEAR(expressed(reading, i, lid).y, expressed(smile, i, lid).y, 0.002 * i.unit);
}

// A base that measured its sitter's smile (a session's smile photo) smiles as far as they do.
TEST(Expression, ABaseSmilesAsItsSitterDid) {
    ImageBase base = faceWithEyes();
    const FaceFeatures average = featuresOf(base, {});
    base.smile = SmileShape{0.03, 0.09, 0.03};
    const FaceFeatures own = featuresOf(base, {});
    EXPECT_EQ(own.smile.up, 0.09);
    const Expression smile{1, 0, 0};
    const double averageLift =
        average.leftCorner.y - expressed(smile, average, average.leftCorner).y;
    const double ownLift = own.leftCorner.y - expressed(smile, own, own.leftCorner).y;
    EXPECT_NEAR(ownLift / averageLift, 0.09 / 0.06, 0.1);
    EXPECT_LT(widthUnder(smile, own), widthUnder(smile, average)) << "less out";
    const Point2 lid{own.eyes->first.x, own.eyes->first.y + 0.14 * own.unit};
    EXPECT_LT(expressed(smile, own, lid).y, expressed(smile, average, lid).y) << "lids higher";
}

// Attention raises the brows, concern the inner brows and presses the lips; neutral moves
// nothing and leaves the frame byte for byte.
TEST(Expression, EachMovesItsOwnFeatures) {
    const ImageBase base = faceWithEyes();
    const FaceFeatures f = featuresOf(base, {});
    ASSERT_TRUE(f.eyes.has_value());
    const Point2 eye = f.eyes->first;
    const Point2 brow{eye.x, eye.y - 0.32 * f.unit};
    const Point2 innerBrow{eye.x + 0.14 * f.unit, eye.y - 0.3 * f.unit};
    const Point2 outerBrow{eye.x - 0.2 * f.unit, eye.y - 0.3 * f.unit};
    EXPECT_LT(expressed({0, 1, 0}, f, brow).y, brow.y - 0.04 * f.unit);
    const double innerUp = innerBrow.y - expressed({0, 0, 1}, f, innerBrow).y;
    const double outerUp = outerBrow.y - expressed({0, 0, 1}, f, outerBrow).y;
    EXPECT_GT(innerUp, 0.03 * f.unit);
    EXPECT_GT(innerUp, 3 * outerUp) << "concern: the inner brows";
    EXPECT_LT(widthUnder({0, 0, 1}, f), f.leftCorner.x - f.rightCorner.x) << "lips pressed";
    const Point2 chin{150, 390};
    EXPECT_NEAR(expressed({1, 1, 1}, f, chin).y, chin.y, 1e-3) << "far from every feature: still";
    const Point2 wild = expressed({1e9, -5, std::nan("")}, f, f.leftCorner);
    EXPECT_NEAR(wild.y, expressed({1, 0, 0}, f, f.leftCorner).y, 1e-9) << "weights held to 0..1";

    RgbaImage frame(base.face.width, base.face.height);
    for (size_t k = 0; k < frame.pixels.size(); ++k) {
        frame.pixels[k] = static_cast<uint8_t>(k * 7 % 251);
    }
    RgbaImage out;
    applyExpression(frame, {}, f, out);
    EXPECT_EQ(out.pixels, frame.pixels);
    applyExpression(frame, {1, 0, 0}, f, out);
    EXPECT_NE(out.pixels, frame.pixels);
    // the rows below every handle are the frame's
    for (int y = 395; y < frame.height; ++y) {
        ASSERT_TRUE(std::equal(out.at(0, y), out.at(0, y) + frame.width * 4, frame.at(0, y))) << y;
    }
}

// The image follows the points: a dot at the mouth's corner is drawn where expressed() says.
TEST(Expression, TheFrameIsDrawnWhereThePointsGo) {
    const ImageBase base = faceWithEyes();
    const FaceFeatures f = featuresOf(base, {});
    RgbaImage frame(base.face.width, base.face.height);
    const Point2 c = f.leftCorner;
    for (int y = 0; y < frame.height; ++y) {
        for (int x = 0; x < frame.width; ++x) {
            uint8_t* p = frame.at(x, y);
            p[0] = p[1] = p[2] = std::hypot(x - c.x, y - c.y) <= 2 ? 250 : 40;
            p[3] = 255;
        }
    }
    RgbaImage out;
    applyExpression(frame, {1, 0, 0}, f, out);
    double sx = 0, sy = 0, n = 0;
    for (int y = 0; y < frame.height; ++y) {
        for (int x = 0; x < frame.width; ++x) {
            const double v = out.at(x, y)[0] - 40.0;
            if (v > 20) {
                sx += v * x, sy += v * y, n += v;
            }
        }
    }
    ASSERT_GT(n, 0);
    const Point2 to = expressed({1, 0, 0}, f, c);
    EXPECT_NEAR(sx / n, to.x, 0.5);
    EXPECT_NEAR(sy / n, to.y, 0.5);
    EXPECT_GT(std::hypot(to.x - c.x, to.y - c.y), 2.0);
}

// Onset and release on the caller's clock, eased over 300 ms, from wherever it is.
TEST(ExpressionBlend, MovesToItsTargetIn300Ms) {
    ExpressionBlend b;
    EXPECT_TRUE(b.at(0).neutral());
    b.target({1, 0, 0}, 10);
    EXPECT_EQ(b.at(10).smile, 0);
    EXPECT_NEAR(b.at(10.15).smile, 0.5, 1e-9);
    EXPECT_EQ(b.at(10.3).smile, 1);
    b.target({0, 0, 1}, 10.45);
    EXPECT_EQ(b.at(10.45).smile, 1);
    EXPECT_GT(b.at(10.6).concern, 0.4);
    EXPECT_LT(b.at(10.6).smile, 0.6);
    EXPECT_TRUE(b.at(11).smile == 0 && b.at(11).concern == 1);
    // a new screen of the same mood, half-way through a change: the change goes on as it was
    b.target({1, 0, 0}, 12);
    const double halfway = b.at(12.15).smile;
    b.target({1, 0, 0}, 12.15);
    EXPECT_EQ(b.at(12.15).smile, halfway);
    EXPECT_EQ(b.at(12.3).smile, 1) << "done when it would have been";
}

}  // namespace
}  // namespace rosto::synth
