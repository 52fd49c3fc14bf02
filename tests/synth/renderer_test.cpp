#include "rosto/synth/renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "rosto/synth/rbf_warp.hpp"
#include "support/synthetic_base.hpp"
#include "synth/helpers.hpp"

namespace rosto::synth {
namespace {

using test::shippedTables;

TEST(HermiteEase, EndpointsAndZeroVelocity) {
    EXPECT_DOUBLE_EQ(hermiteEase(0), 0);
    EXPECT_DOUBLE_EQ(hermiteEase(1), 1);
    EXPECT_DOUBLE_EQ(hermiteEase(0.5), 0.5);
    const double e = 1e-6;
    EXPECT_NEAR((hermiteEase(e) - hermiteEase(0)) / e, 0, 1e-5);
    EXPECT_NEAR((hermiteEase(1) - hermiteEase(1 - e)) / e, 0, 1e-5);
    for (double s = 0; s < 1; s += 0.01) {
        EXPECT_LT(hermiteEase(s), hermiteEase(s + 0.01));
    }
}

// A small base whose images are smooth, so that the renderer's coarse warp grid and fixed-point
// sampling can be held to 1 LSB of an exact reference.
ImageBase smoothBase() {
    test::SyntheticBaseSize size{96, 100, 16, 40, 64, 48};
    ImageBase base = test::makeSyntheticBase(shippedTables(), size);
    for (size_t v = 0; v < base.mouths.size(); ++v) {
        auto& img = base.mouths[v].image;
        for (int y = 0; y < img.height; ++y) {
            for (int x = 0; x < img.width; ++x) {
                for (int c = 0; c < 3; ++c) {
                    img.at(x, y)[c] = static_cast<uint8_t>(
                        128 + 60 * std::sin(x * 0.15 + static_cast<double>(v) + c) *
                                  std::cos(y * 0.12 - c));
                }
            }
        }
    }
    return base;
}

// Exact double-precision reference of docs/system.md's animation step for one frame.
double referenceSample(const RgbaImage& img, Point2 q, int c) {
    const double x = std::clamp(q.x, 0.0, img.width - 1.0);
    const double y = std::clamp(q.y, 0.0, img.height - 1.0);
    const int x0 = static_cast<int>(std::floor(x));
    const int y0 = static_cast<int>(std::floor(y));
    const int x1 = std::min(x0 + 1, img.width - 1);
    const int y1 = std::min(y0 + 1, img.height - 1);
    const double fx = x - x0;
    const double fy = y - y0;
    const double top = img.at(x0, y0)[c] * (1 - fx) + img.at(x1, y0)[c] * fx;
    const double bottom = img.at(x0, y1)[c] * (1 - fx) + img.at(x1, y1)[c] * fx;
    return top * (1 - fy) + bottom * fy;
}

// The pose at time t written out from docs/system.md, not through poseAt: the keys around t, the
// position s between them, the ease 3s² − 2s³ on both coordinates of every anchor, the dissolve
// by the same ease.
Pose referencePose(const VisemeTrack& track, const ImageBase& base, double t) {
    Pose pose;
    size_t k = 0;
    while (k + 1 < track.keys.size() && track.keys[k + 1].timeMs <= t) {
        ++k;
    }
    if (t < track.keys.front().timeMs || k + 1 >= track.keys.size()) {
        const KeyPose& only =
            t < track.keys.front().timeMs ? track.keys.front() : track.keys.back();
        pose.from = pose.to = only.viseme;
        pose.anchors = base.mouths[only.viseme].anchors;
        return pose;
    }
    const KeyPose& k0 = track.keys[k];
    const KeyPose& k1 = track.keys[k + 1];
    const double s = (t - k0.timeMs) / (k1.timeMs - k0.timeMs);
    const double h = s * s * (3 - 2 * s);
    pose.from = k0.viseme;
    pose.to = k1.viseme;
    pose.blend = k0.viseme == k1.viseme ? 0 : h;
    const auto& a0 = base.mouths[k0.viseme].anchors;
    const auto& a1 = base.mouths[k1.viseme].anchors;
    for (size_t i = 0; i < a0.size(); ++i) {
        pose.anchors.push_back(
            {a0[i].x + (a1[i].x - a0[i].x) * h, a0[i].y + (a1[i].y - a0[i].y) * h});
    }
    return pose;
}

RgbaImage referenceFrame(const ImageBase& base, const Pose& pose) {
    RgbaImage out = base.face;
    const auto w0 = RbfWarp::fit(pose.anchors, base.mouths[pose.from].anchors);
    const auto w1 = RbfWarp::fit(pose.anchors, base.mouths[pose.to].anchors);
    for (int y = 0; y < base.cropHeight(); ++y) {
        for (int x = 0; x < base.cropWidth(); ++x) {
            const double alpha = base.mask.at(x, y) / 255.0;
            const Point2 p{static_cast<double>(x), static_cast<double>(y)};
            uint8_t* dst = out.at(base.cropX + x, base.cropY + y);
            for (int c = 0; c < 3; ++c) {
                const double v0 = referenceSample(base.mouths[pose.from].image, (*w0)(p), c);
                const double v1 = referenceSample(base.mouths[pose.to].image, (*w1)(p), c);
                const double mouth = (1 - pose.blend) * v0 + pose.blend * v1;
                dst[c] = static_cast<uint8_t>(std::lround(alpha * mouth + (1 - alpha) * dst[c]));
            }
        }
    }
    return out;
}

int maxChannelDifference(const RgbaImage& a, const RgbaImage& b) {
    int worst = 0;
    for (size_t i = 0; i < a.pixels.size(); ++i) {
        worst = std::max(worst, std::abs(int(a.pixels[i]) - int(b.pixels[i])));
    }
    return worst;
}

VisemeTrack trackOf(const std::string& phones) {
    return buildVisemeTrack(test::phonesOf(phones), shippedTables());
}

TEST(Renderer, GoldenFramesMatchTheExactReferenceWithin1Lsb) {
    const ImageBase base = smoothBase();
    const VisemeTrack track = trackOf("p a ɾ t i d ʊ");
    Renderer renderer(base);
    RgbaImage frame;
    int frames = 0;
    for (double t = 0; t <= track.endMs; t += 13) {
        renderer.renderFrame(poseAt(track, base, t), frame);
        const RgbaImage expected = referenceFrame(base, referencePose(track, base, t));
        ASSERT_EQ(frame.width, expected.width);
        EXPECT_LE(maxChannelDifference(frame, expected), 1) << "t = " << t << " ms";
        ++frames;
    }
    EXPECT_GT(frames, 50);
}

// Where the key images mark the mouth's opening in their alpha, the inside dissolves by the ease
// once more (it switches faster than the skin): deep inside, the frame is the exact reference with
// that weight; away from the opening, the reference with the motion's.
TEST(Renderer, InsideTheMouthsOpeningTheDissolveFollowsTheEaseOnceMore) {
    ImageBase base = smoothBase();  // its crop is 64x48
    const int left = 18, right = 46, top = 14, bottom = 34;
    for (auto& m : base.mouths) {
        for (int y = top; y < bottom; ++y) {
            for (int x = left; x < right; ++x) {
                m.image.at(x, y)[3] = 0;
            }
        }
    }
    const VisemeId from = *shippedTables().findViseme("p1");
    const VisemeId to = *shippedTables().findViseme("a");
    const Pose pose = poseBetween(base, from, to, 0.3);
    Pose sharper = pose;
    sharper.blend = hermiteEase(pose.blend);
    Renderer renderer(base);
    RgbaImage frame;
    renderer.renderFrame(pose, frame);
    const RgbaImage inside = referenceFrame(base, sharper);
    const RgbaImage outside = referenceFrame(base, pose);
    const auto w0 = RbfWarp::fit(pose.anchors, base.mouths[from].anchors);
    const auto w1 = RbfWarp::fit(pose.anchors, base.mouths[to].anchors);
    ASSERT_TRUE(w0 && w1);
    const auto within = [&](Point2 q, double margin) {
        return q.x >= left + margin && q.x <= right - 1 - margin && q.y >= top + margin &&
               q.y <= bottom - 1 - margin;
    };
    int deep = 0, away = 0, distinct = 0;
    for (int y = 0; y < base.cropHeight(); ++y) {
        for (int x = 0; x < base.cropWidth(); ++x) {
            const Point2 p{static_cast<double>(x), static_cast<double>(y)};
            const Point2 q0 = (*w0)(p);
            const Point2 q1 = (*w1)(p);
            const int fx = base.cropX + x;
            const int fy = base.cropY + y;
            for (int c = 0; c < 3; ++c) {
                if (within(q0, 1.5) && within(q1, 1.5)) {
                    EXPECT_LE(std::abs(frame.at(fx, fy)[c] - inside.at(fx, fy)[c]), 1)
                        << x << "," << y;
                    deep += c == 0;
                    distinct +=
                        c == 0 && std::abs(inside.at(fx, fy)[c] - outside.at(fx, fy)[c]) > 2;
                } else if (!within(q0, -2) && !within(q1, -2)) {
                    EXPECT_LE(std::abs(frame.at(fx, fy)[c] - outside.at(fx, fy)[c]), 1)
                        << x << "," << y;
                    away += c == 0;
                }
            }
        }
    }
    EXPECT_GT(deep, 100);
    EXPECT_GT(away, 500);
    EXPECT_GT(distinct, 20) << "the two weights must give frames apart, or this shows nothing";
}

TEST(Renderer, FrameAtAKeyPoseIsThatVisemeComposited) {
    const ImageBase base = test::makeSyntheticBase(shippedTables(), {120, 120, 20, 30, 80, 70});
    const VisemeTrack track = trackOf("p a ɾ t i d ʊ");
    Renderer renderer(base);
    RgbaImage frame;
    for (size_t k = 0; k < track.keys.size(); ++k) {
        const auto& key = track.keys[k];
        renderer.renderFrame(poseAt(track, base, key.timeMs), frame);
        const RgbaImage& v = base.mouths[key.viseme].image;
        int worst = 0;
        for (int y = 0; y < base.cropHeight(); ++y) {
            for (int x = 0; x < base.cropWidth(); ++x) {
                const double alpha = base.mask.at(x, y) / 255.0;
                const uint8_t* b = base.face.at(base.cropX + x, base.cropY + y);
                const uint8_t* f = frame.at(base.cropX + x, base.cropY + y);
                for (int c = 0; c < 3; ++c) {
                    const double expected =
                        alpha * v.at(x, y)[c] + (1 - alpha) * b[c];  // α·v + (1−α)·b
                    worst = std::max(worst,
                                     static_cast<int>(std::ceil(std::abs(f[c] - expected) - 0.5)));
                }
            }
        }
        EXPECT_LE(worst, 1) << "key " << k << " at " << key.timeMs << " ms";
    }
    // Outside the crop the frame is the base face, untouched.
    EXPECT_EQ(frame.at(0, 0)[0], base.face.at(0, 0)[0]);
    EXPECT_EQ(frame.at(119, 119)[1], base.face.at(119, 119)[1]);
}

TEST(Renderer, MouthRegionCarriesTheMaskAsAlpha) {
    const ImageBase base = test::makeSyntheticBase(shippedTables(), {120, 120, 20, 30, 80, 70});
    const VisemeTrack track = trackOf("m a");
    Renderer renderer(base);
    RgbaImage mouth;
    renderer.renderMouth(poseAt(track, base, 150), mouth);
    ASSERT_EQ(mouth.width, 80);
    ASSERT_EQ(mouth.height, 70);
    for (int y = 0; y < 70; ++y) {
        for (int x = 0; x < 80; ++x) {
            ASSERT_EQ(mouth.at(x, y)[3], base.mask.at(x, y));
        }
    }
    // Compositing the mouth region on the face gives the full frame (what a GPU would do).
    RgbaImage frame;
    renderer.renderFrame(poseAt(track, base, 150), frame);
    int worst = 0;
    for (int y = 0; y < 70; ++y) {
        for (int x = 0; x < 80; ++x) {
            const double a = mouth.at(x, y)[3] / 255.0;
            for (int c = 0; c < 3; ++c) {
                const double e = a * mouth.at(x, y)[c] + (1 - a) * base.face.at(20 + x, 30 + y)[c];
                worst = std::max(
                    worst,
                    static_cast<int>(std::ceil(std::abs(frame.at(20 + x, 30 + y)[c] - e) - 0.5)));
            }
        }
    }
    EXPECT_LE(worst, 1);
}

TEST(Renderer, SameInputsGiveBitIdenticalPixels) {
    const ImageBase base = test::makeSyntheticBase(shippedTables(), {120, 120, 20, 30, 80, 70});
    const VisemeTrack track = trackOf("f l o ɾ");
    Renderer a(base);
    Renderer b(base);
    RgbaImage fa;
    RgbaImage fb;
    for (double t = 0; t < track.endMs; t += 7.5) {
        a.renderFrame(poseAt(track, base, t), fa);
        b.renderFrame(poseAt(track, base, t), fb);
        ASSERT_EQ(fa.pixels, fb.pixels) << t;
    }
    // and rendering in another order does not change a frame (no hidden state)
    a.renderFrame(poseAt(track, base, 211), fa);
    b.renderFrame(poseAt(track, base, 40), fb);
    b.renderFrame(poseAt(track, base, 211), fb);
    EXPECT_EQ(fa.pixels, fb.pixels);
}

// The renderer keeps the kernel values of anchors that no key image moves (a base's border and
// collar). Its frames are those of a renderer that cannot keep them (the same base but for one
// key image the frames never use, whose corners are moved), bit for bit; and a frame whose
// anchors move one of them is rendered as a new renderer renders it.
TEST(Renderer, AnchorsTheKeyImagesHoldStillGiveTheSameFramesAndMayStillMove) {
    ImageBase base = smoothBase();
    const double w = base.cropWidth() - 1, h = base.cropHeight() - 1;
    for (auto& m : base.mouths) {
        for (const Point2 corner : {Point2{0, 0}, Point2{w, 0}, Point2{0, h}, Point2{w, h}}) {
            m.anchors.push_back(corner);
        }
    }
    const VisemeTrack track = trackOf("p a ɾ t i");
    const VisemeId unused = *shippedTables().findViseme("ɔ");
    for (const KeyPose& k : track.keys) {
        ASSERT_NE(k.viseme, unused);
    }
    ImageBase moving = base;
    for (size_t i = moving.mouths[unused].anchors.size() - 4;
         i < moving.mouths[unused].anchors.size(); ++i) {
        moving.mouths[unused].anchors[i].x += 0.5;
    }
    Renderer renderer(base);
    Renderer computing(moving);
    RgbaImage frame, expected;
    int frames = 0;
    for (double t = 0; t <= track.endMs; t += 17) {
        renderer.renderFrame(poseAt(track, base, t), frame);
        computing.renderFrame(poseAt(track, moving, t), expected);
        ASSERT_EQ(frame.pixels, expected.pixels) << "t = " << t << " ms";
        ++frames;
    }
    EXPECT_GT(frames, 20);

    Pose moved = poseAt(track, base, 60);
    moved.anchors.back() = {w - 6, h - 9};  // a corner pulled inwards
    Renderer fresh(base);
    fresh.renderFrame(moved, expected);
    renderer.renderFrame(moved, frame);
    EXPECT_EQ(frame.pixels, expected.pixels);
    computing.renderFrame(moved, expected);
    EXPECT_EQ(frame.pixels, expected.pixels);
    // and back: the corner where the key images have it again
    renderer.renderFrame(poseAt(track, base, 60), frame);
    computing.renderFrame(poseAt(track, moving, 60), expected);
    EXPECT_EQ(frame.pixels, expected.pixels);
}

TEST(Renderer, FramesBetweenKeyPosesDiffer) {
    const ImageBase base = test::makeSyntheticBase(shippedTables(), {120, 120, 20, 30, 80, 70});
    const VisemeTrack track = trackOf("m a");  // keys: # 0, p1 50, a 150, # 200
    Renderer r(base);
    RgbaImage f1;
    RgbaImage f2;
    r.renderFrame(poseAt(track, base, 60), f1);
    r.renderFrame(poseAt(track, base, 140), f2);
    EXPECT_GT(maxChannelDifference(f1, f2), 30);
}

TEST(PoseAt, HermiteAnchorsBetweenKeys) {
    const ImageBase base = test::makeSyntheticBase(shippedTables(), {120, 120, 20, 30, 80, 70});
    const VisemeTrack track = trackOf("u i");  // rounded to spread: the corners move in x
    const auto& a0 = base.mouths[track.keys[1].viseme].anchors;
    const auto& a1 = base.mouths[track.keys[2].viseme].anchors;
    const Pose quarter = poseAt(track, base, 75);  // s = 0.25 between 50 and 150
    const double h = 3 * 0.0625 - 2 * 0.015625;
    bool xMoves = false;
    for (size_t i = 0; i < a0.size(); ++i) {
        EXPECT_NEAR(quarter.anchors[i].x, a0[i].x + (a1[i].x - a0[i].x) * h, 1e-12) << i;
        EXPECT_NEAR(quarter.anchors[i].y, a0[i].y + (a1[i].y - a0[i].y) * h, 1e-12) << i;
        xMoves = xMoves || std::abs(a1[i].x - a0[i].x) > 1;
    }
    ASSERT_TRUE(xMoves) << "the test needs anchors that move in x too";
    EXPECT_NEAR(quarter.blend, h, 1e-12) << "the dissolve follows the motion";
    // before the start and after the end: rest
    EXPECT_EQ(poseAt(track, base, -10).from, shippedTables().restViseme());
    EXPECT_EQ(poseAt(track, base, 1e6).to, shippedTables().restViseme());
}

}  // namespace
}  // namespace rosto::synth
