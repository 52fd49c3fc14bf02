#include "rosto/synth/head_motion.hpp"
#include "rosto/synth/resample.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace rosto::synth {
namespace {

Transcription timed(const std::vector<std::pair<std::string, double>>& phones) {
    Transcription t;
    double at = 0;
    for (const auto& [symbol, ms] : phones) {
        t.phones.push_back({symbol, at, ms, 0});
        at += ms;
    }
    return t;
}

// "Bom dia. Tudo bem?" as eSpeak times it, roughly: two phrases, a sentence pause between.
Transcription bomDiaTudoBem() {
    return timed({{"#", 200},
                  {"b", 60},
                  {"ˈõ", 140},
                  {"d", 50},
                  {"ʒ", 60},
                  {"ˈi", 130},
                  {"a", 160},
                  {"#", 320},
                  {"t", 60},
                  {"ˈu", 110},
                  {"d", 50},
                  {"u", 70},
                  {"b", 60},
                  {"ˈẽ", 220},
                  {"#", 400}});
}

// Whatever the utterance, no pose goes beyond ±2°, ±1.5 % of the face's height, ±1 %: random
// phones, pauses, stresses and questions, sampled every 10 ms from before the start to well
// after the end.
TEST(HeadMotion, StaysWithinItsBoundsForAnyUtterance) {
    std::mt19937 random(47);
    const std::vector<std::string> symbols = {"#", "a", "ˈa", "p", "s", "ˈe", "u", "#", "m"};
    double widestTurn = 0;
    for (int u = 0; u < 200; ++u) {
        std::vector<std::pair<std::string, double>> phones;
        const int n = std::uniform_int_distribution<int>(1, 60)(random);
        for (int i = 0; i < n; ++i) {
            phones.push_back({symbols[random() % symbols.size()],
                              std::uniform_real_distribution<double>(10, 600)(random)});
        }
        const Transcription t = timed(phones);
        const HeadMotion motion(t, random() % 2 == 0);
        for (double ms = -2000; ms < t.endMs() + 3000; ms += 10) {
            const HeadPose p = motion.at(ms);
            ASSERT_LE(std::abs(p.rotationDeg), kHeadMaxRotationDeg) << u << " at " << ms;
            ASSERT_LE(std::abs(p.dx), kHeadMaxShift) << u << " at " << ms;
            ASSERT_LE(std::abs(p.dy), kHeadMaxShift) << u << " at " << ms;
            ASSERT_LE(std::abs(p.scale - 1), kHeadMaxScale) << u << " at " << ms;
            widestTurn = std::max(widestTurn, std::abs(p.rotationDeg));
        }
    }
    EXPECT_GT(widestTurn, 0.5) << "it moves";
}

// The head dips once after each phrase: the lowest point within 100 ms of the phrase's end
// (the pause after "dia", the end of "bem").
TEST(HeadMotion, NodsAtThePhraseEnds) {
    const Transcription t = bomDiaTudoBem();
    const HeadMotion motion(t, false);
    ASSERT_EQ(motion.phraseEnds().size(), 2u);
    EXPECT_DOUBLE_EQ(motion.phraseEnds()[0], 800);
    EXPECT_DOUBLE_EQ(motion.phraseEnds()[1], 1690);
    for (const double end : motion.phraseEnds()) {
        double lowest = -1, deepest = -1;
        for (double ms = end - 250; ms <= end + 250; ms += 5) {
            // the nod against the sway at the same instant
            const double dip = motion.at(ms).dy - idleSway(ms / 1000).dy;
            if (dip > deepest) {
                deepest = dip, lowest = ms;
            }
        }
        EXPECT_LE(std::abs(lowest - end), 100) << "the nod after " << end;
        EXPECT_GT(deepest, 0.004) << "a nod one can see, after " << end;
    }
    // and nothing between the two nods but the sway and the stresses' small lifts
    EXPECT_LT(motion.at(1250).dy - idleSway(1.25).dy, 0.001);
}

// A barge-in stops the speech mid-phrase: the head nods where it stopped and then only sways —
// no nod where the unsaid phrase would have ended, no question's tilt.
TEST(HeadMotion, StoppedMidPhraseItNodsThereAndNothingLater) {
    const Transcription t = bomDiaTudoBem();
    const HeadMotion asked(t, true);
    const HeadMotion stopped = asked.stoppedAt(1200);
    ASSERT_EQ(stopped.phraseEnds().size(), 2u);
    EXPECT_DOUBLE_EQ(stopped.phraseEnds()[0], 800);
    EXPECT_DOUBLE_EQ(stopped.phraseEnds()[1], 1200);
    EXPECT_GT(stopped.at(1280).dy - idleSway(1.28).dy, 0.004) << "the nod where it stopped";
    for (double ms = 1700; ms < 3000; ms += 10) {
        const HeadPose p = stopped.at(ms), sway = idleSway(ms / 1000);
        ASSERT_NEAR(p.dy, sway.dy, 1e-3) << "no nod at " << ms;
        ASSERT_NEAR(p.rotationDeg, sway.rotationDeg, 0.05) << "no tilt at " << ms;
    }
    EXPECT_GT(asked.at(1760).dy - idleSway(1.76).dy, 0.004) << "unstopped, it nods there";
    EXPECT_EQ(asked.stoppedAt(5000).phraseEnds(), asked.phraseEnds()) << "after the end: as it was";
}

// A question tilts the head through its last phrase; a statement does not.
TEST(HeadMotion, AQuestionTiltsTheHeadThroughItsLastPhrase) {
    const Transcription t = bomDiaTudoBem();
    const HeadMotion asked(t, true), said(t, false);
    EXPECT_GT(asked.at(1600).rotationDeg - said.at(1600).rotationDeg, 1.0);
    EXPECT_NEAR(asked.at(400).rotationDeg, said.at(400).rotationDeg, 1e-9) << "the first phrase";
    EXPECT_NEAR(asked.at(3000).rotationDeg, said.at(3000).rotationDeg, 1e-9) << "over after it";
}

// In silence the head sways slowly, a third of the speaking motion: a small range over 20 s, no
// frame-to-frame jump at 25 fps; while speaking it moves more.
TEST(HeadMotion, SwaysSlowlyInSilenceAndMovesMoreInSpeech) {
    double low = 1e9, high = -1e9, step = 0;
    for (double s = 0; s < 20; s += 0.04) {
        const double r = idleSway(s).rotationDeg;
        low = std::min(low, r), high = std::max(high, r);
        step = std::max(step, std::abs(idleSway(s + 0.04).rotationDeg - r));
    }
    EXPECT_GT(high - low, 0.2);
    EXPECT_LT(high - low, 0.5);
    EXPECT_LT(step, 0.02) << "0.1-0.3 Hz: smooth at 25 fps";
    const Transcription t = timed({{"a", 4000}});
    const HeadMotion motion(t, false);
    double sLow = 1e9, sHigh = -1e9, iLow = 1e9, iHigh = -1e9;
    for (double ms = 500; ms < 3500; ms += 40) {
        sLow = std::min(sLow, motion.at(ms).rotationDeg);
        sHigh = std::max(sHigh, motion.at(ms).rotationDeg);
        iLow = std::min(iLow, idleSway(ms / 1000).rotationDeg);
        iHigh = std::max(iHigh, idleSway(ms / 1000).rotationDeg);
    }
    EXPECT_GT(sHigh - sLow, 2 * (iHigh - iLow)) << "speaking moves more than the sway";
}

// Off (amplitude 0): every pose is exactly still, so the frames are today's byte for byte.
TEST(HeadMotion, OffIsExactlyStill) {
    const HeadMotion off(bomDiaTudoBem(), true, 0.0);
    for (double ms = -500; ms < 3000; ms += 7) {
        EXPECT_TRUE(off.at(ms).still()) << ms;
    }
    EXPECT_TRUE(idleSway(12.5, 0.0).still());
}

// A grey picture with white dots where asked.
RgbaImage dotted(int w, int h, const std::vector<Point2>& dots) {
    RgbaImage image(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            uint8_t* p = image.at(x, y);
            p[0] = p[1] = p[2] = 40, p[3] = 255;
            for (const Point2 d : dots) {
                if (std::hypot(x - d.x, y - d.y) <= 1.5) {
                    p[0] = p[1] = p[2] = 250;
                }
            }
        }
    }
    return image;
}

// The brightness-weighted centre of what is bright within r of `near`.
Point2 centroid(const RgbaImage& image, Point2 near, double r) {
    double sx = 0, sy = 0, n = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const double v = image.at(x, y)[0] - 40.0;
            if (v > 20 && std::hypot(x - near.x, y - near.y) <= r) {
                sx += v * x, sy += v * y, n += v;
            }
        }
    }
    return n > 0 ? Point2{sx / n, sy / n} : Point2{-1, -1};
}

// A still pose leaves the frame as it was, byte for byte: with the motion off the kiosk's and
// the export's frames are today's.
TEST(MoveHead, AStillPoseIsTheFrameByteForByte) {
    RgbaImage frame(37, 53);
    std::mt19937 random(3);
    for (auto& v : frame.pixels) {
        v = static_cast<uint8_t>(random());
    }
    RgbaImage out;
    moveHead(frame, HeadPose{}, HeadFrame{{18, 40}, 40, 4, 53}, out);
    EXPECT_EQ(out.pixels, frame.pixels);
}

// The head turns and shifts about the neck; the shoulders, below the neck's band, stay: a dot
// 90 px above the pivot goes 90 × sin 2° to the right for a 2° tilt (clockwise) and 2 px down for
// a shift of 1 % of a 200 px face; a dot on the shoulders does not move at all.
TEST(MoveHead, TheHeadMovesAboutTheNeckAndTheShouldersStay) {
    const Point2 eye = {60, 30}, shoulder = {100, 180};
    const RgbaImage frame = dotted(160, 200, {eye, shoulder});
    const HeadFrame neck{{60, 120}, 120, 10, 200};
    RgbaImage out;
    moveHead(frame, HeadPose{2.0, 0, 0, 1}, neck, out);
    const Point2 turned = centroid(out, eye, 8);
    EXPECT_NEAR(turned.x, eye.x + 90 * std::sin(2 * M_PI / 180), 0.3);
    EXPECT_NEAR(turned.y, eye.y + 90 * (1 - std::cos(2 * M_PI / 180)), 0.3);
    moveHead(frame, HeadPose{0, 0, 0.01, 1}, neck, out);
    EXPECT_NEAR(centroid(out, eye, 8).y, eye.y + 2, 0.2);
    for (int y = 131; y < 200; ++y) {
        for (int x = 0; x < 160; ++x) {
            ASSERT_EQ(out.at(x, y)[0], frame.at(x, y)[0]) << x << "," << y;
        }
    }
}

// An image base's neck: a little below the chin at its lowest (P5 of the widest-open viseme),
// the pivot at the crop's middle; without a P5, below the crop.
TEST(MoveHead, ABasesNeckIsJustBelowItsChin) {
    ImageBase base;
    base.face = RgbaImage(300, 400);
    base.cropX = 100, base.cropY = 200;
    base.mask = GreyImage(100, 120);
    EXPECT_GT(headFrameOf(base).neckY, 320) << "no P5: below the crop";
    base.anchorNames = {"P1", "P5"};
    base.mouths = {MouthImage{RgbaImage(100, 120), {{50, 10}, {50, 70}}},
                   MouthImage{RgbaImage(100, 120), {{50, 10}, {50, 90}}}};
    const HeadFrame f = headFrameOf(base);
    EXPECT_DOUBLE_EQ(f.pivot.x, 150);
    EXPECT_DOUBLE_EQ(f.neckY, 200 + 90 + 0.05 * 400);
    EXPECT_DOUBLE_EQ(f.height, 400);
}

// The kiosk draws the head again only when the pose has moved it by a fifth of a pixel: the
// bound must hold for every point of the face, here the dot farthest from the pivot.
TEST(MoveHead, APosesDistanceBoundsHowFarAnyPointMoves) {
    const Point2 corner = {8, 8};
    const RgbaImage frame = dotted(160, 200, {corner});
    const HeadFrame neck{{60, 120}, 120, 10, 200};
    EXPECT_EQ(headPoseDistance(HeadPose{}, HeadPose{}, neck), 0);
    RgbaImage out;
    for (const HeadPose& p :
         {HeadPose{1.5, 0, 0, 1}, HeadPose{0, 0.01, -0.01, 1}, HeadPose{-1, 0.005, 0.002, 1.01}}) {
        moveHead(frame, p, neck, out);
        const Point2 moved = centroid(out, corner, 8);
        const double travelled = std::hypot(moved.x - corner.x, moved.y - corner.y);
        EXPECT_GT(travelled, 0.5);
        EXPECT_GE(headPoseDistance(HeadPose{}, p, neck) + 0.2, travelled);
        EXPECT_LE(headPoseDistance(HeadPose{}, p, neck), 10 * travelled) << "a useful bound";
    }
}

// The kiosk lays the mouth and the blink on the face before the head moves, as the screen's
// alpha blending laid them before: opaque is the layer, clear is the face, half is between; a
// layer reaching past the face's edge is cut there.
TEST(BlendOver, LaysAStraightAlphaLayerAsTheScreenDoes) {
    RgbaImage face(4, 2);
    for (size_t i = 0; i < face.pixels.size(); i += 4) {
        face.pixels[i] = 200, face.pixels[i + 1] = 100, face.pixels[i + 2] = 0;
        face.pixels[i + 3] = 255;
    }
    RgbaImage layer(3, 3);
    const uint8_t opaque[4] = {10, 20, 30, 255}, clear[4] = {90, 90, 90, 0},
                  half[4] = {0, 0, 255, 128};
    std::copy(opaque, opaque + 4, layer.at(0, 0));
    std::copy(clear, clear + 4, layer.at(1, 0));
    std::copy(half, half + 4, layer.at(2, 0));
    const RgbaImage untouched = face;
    blendOver(face, layer, 1, -1);  // its only visible row above the face, the rest clear
    EXPECT_EQ(face.pixels, untouched.pixels);
    RgbaImage row(3, 1);
    std::copy(opaque, opaque + 4, row.at(0, 0));
    std::copy(clear, clear + 4, row.at(1, 0));
    std::copy(half, half + 4, row.at(2, 0));
    blendOver(face, row, 1, 1);
    EXPECT_EQ(std::vector<int>(face.at(1, 1), face.at(1, 1) + 4),
              (std::vector<int>{10, 20, 30, 255}));
    EXPECT_EQ(std::vector<int>(face.at(2, 1), face.at(2, 1) + 4),
              (std::vector<int>{200, 100, 0, 255}));
    EXPECT_EQ(std::vector<int>(face.at(3, 1), face.at(3, 1) + 4),
              (std::vector<int>{100, 50, 128, 255}));
    EXPECT_EQ(std::vector<int>(face.at(0, 1), face.at(0, 1) + 4),
              (std::vector<int>{200, 100, 0, 255}))
        << "left of the layer: untouched";
    blendOver(face, row, 3, 0);  // two of its three pixels past the right edge: cut
    EXPECT_EQ(face.at(3, 0)[0], 10);
}

}  // namespace
}  // namespace rosto::synth
