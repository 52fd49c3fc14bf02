// The renderer's instruction-set paths (scalar, SSE2, AVX2) must give the same bits: kernel by
// kernel on random data, and frame by frame through the whole renderer.

#include "rosto/synth/detail/pixel_kernels.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rosto/synth/renderer.hpp"
#include "support/synthetic_base.hpp"
#include "synth/helpers.hpp"

namespace rosto::synth {
namespace {

const std::vector<Simd>& supportedPaths() {
    static const std::vector<Simd> paths = [] {
        std::vector<Simd> out;
        for (Simd s : {Simd::Scalar, Simd::Sse2, Simd::Avx2}) {
            if (simdSupported(s)) {
                out.push_back(s);
            } else {
                std::cout << "[ INFO ] this build or CPU has no " << simdName(s) << " path\n";
            }
        }
        return out;
    }();
    return paths;
}

template <typename T>
std::vector<T> randomBytes(std::mt19937& rng, size_t n, int maxValue) {
    std::uniform_int_distribution<int> value(0, maxValue);
    std::vector<T> out(n);
    for (auto& v : out) {
        v = static_cast<T>(value(rng));
    }
    return out;
}

TEST(PixelKernels, WarpRowIsTheSameOnEveryPath) {
    std::mt19937 rng(99);
    for (int trial = 0; trial < 400; ++trial) {
        // odd sizes, a one-column image now and then, and positions far outside the image so
        // that clamping at every edge is exercised
        const int w = trial % 37 == 0 ? 1 : 2 + static_cast<int>(rng() % 70);
        const int h = 1 + static_cast<int>(rng() % 40);
        auto pixels = randomBytes<uint8_t>(rng, static_cast<size_t>(w) * h * 4, 255);
        if (trial % 5 == 0) {
            std::fill(pixels.begin(), pixels.end(), 0);
        }
        const int width = 8 + static_cast<int>(rng() % 90);
        const int nodes = width / detail::kWarpCell + 2;
        std::uniform_int_distribution<int32_t> position(-20 * 256, (std::max(w, h) + 20) * 256);
        std::vector<int32_t> nodeX(static_cast<size_t>(nodes));
        std::vector<int32_t> nodeY(nodeX.size());
        for (int g = 0; g < nodes; ++g) {
            nodeX[g] = position(rng);
            nodeY[g] = position(rng);
        }
        const int begin = static_cast<int>(rng() % static_cast<unsigned>(width));
        const int end = begin + static_cast<int>(rng() % static_cast<unsigned>(width - begin + 1));
        // every other trial dissolves over samples already there, now and then with a sharper
        // weight inside the opening; opaque rows (alpha 255 under and in the image) take the
        // vector paths' shortcut
        std::vector<uint16_t> under =
            randomBytes<uint16_t>(rng, static_cast<size_t>(width) * 4, 65280);
        detail::Dissolve over;
        if (trial % 2 == 1) {
            over.under = under.data();
            over.blend = static_cast<uint32_t>(rng() % 257);
            if (trial % 4 == 1) {
                const int low = -static_cast<int>(over.blend);
                over.sharpen = low + static_cast<int>(rng() % 257);  // blend + sharpen in 0..256
            }
            if (trial % 8 == 1) {
                for (size_t i = 3; i < pixels.size(); i += 4) {
                    pixels[i] = 255;
                }
                for (size_t i = 3; i < under.size(); i += 4) {
                    under[i] = 65280;
                }
            }
        }
        std::vector<uint16_t> expected(static_cast<size_t>(width) * 4, 7);
        detail::warpRow(Simd::Scalar, {pixels.data(), w, h}, nodeX.data(), nodeY.data(), begin, end,
                        expected.data(), over);
        for (Simd simd : supportedPaths()) {
            std::vector<uint16_t> got(expected.size(), 7);
            detail::warpRow(simd, {pixels.data(), w, h}, nodeX.data(), nodeY.data(), begin, end,
                            got.data(), over);
            ASSERT_EQ(got, expected) << simdName(simd) << " trial " << trial;
        }
    }
}

// The scalar dissolve on values worked by hand: the key image's samples, then the other's over
// them.
TEST(PixelKernels, DissolveIsTheWeightedMeanOfTheTwoSamples) {
    const uint8_t white[8] = {255, 255, 255, 255, 255, 255, 255, 255};
    const int32_t nodes[2] = {0, 0};  // both pixels sample the top-left pixel exactly
    const uint16_t under[8] = {0, 100 * 256, 65280, 0, 0, 0, 0, 0};
    uint16_t out[8];
    detail::warpRow(Simd::Scalar, {white, 2, 1}, nodes, nodes, 0, 2, out, {under, 64});
    EXPECT_EQ(out[0], (255 * 256 * 64 + 128) >> 8);                    // 1/4 of white
    EXPECT_EQ(out[1], (100 * 256 * 192 + 255 * 256 * 64 + 128) >> 8);  // 3/4 of 100, 1/4 of 255
    EXPECT_EQ(out[2], 65280);
    detail::warpRow(Simd::Scalar, {white, 2, 1}, nodes, nodes, 0, 2, out, {under, 0});
    EXPECT_EQ(out[1], 100 * 256) << "blend 0 keeps what was there";
    // Inside the opening (the sample's alpha 0, and what is under it too) the weight moves by
    // `sharpen`; where only the sample is, by the sample's share (blend / 256) of it.
    const uint8_t open[8] = {255, 255, 255, 0, 255, 255, 255, 0};
    const uint16_t inside[8] = {0, 0, 0, 0, 0, 0, 0, 65280};
    detail::warpRow(Simd::Scalar, {open, 2, 1}, nodes, nodes, 0, 2, out, {inside, 64, 40});
    EXPECT_EQ(out[0], (255 * 256 * 104 + 128) >> 8) << "blend 64 + 40";
    // pixel 1: o = (0·192 + 65280·64 + 128) >> 8 = 16320, t = 64 + ((40·63 + 128) >> 8) = 74
    EXPECT_EQ(out[4], (255 * 256 * 74 + 128) >> 8);
}

// The grid nodes' rounding is std::lround's, halves and all.
TEST(PixelKernels, RoundingIsLroundsEverywhere) {
    std::vector<double> values = {0.0,
                                  -0.0,
                                  0.5,
                                  -0.5,
                                  1.5,
                                  -1.5,
                                  2.5,
                                  -2.5,
                                  0.49999999999999994,
                                  -0.49999999999999994,
                                  1e-300,
                                  16777216.5,
                                  -16777216.5,
                                  16777215.999999998,
                                  2147483647.0,
                                  -2147483647.0};
    std::mt19937 random(7);
    std::uniform_real_distribution<double> wide(-16777216.0, 16777216.0);
    std::uniform_int_distribution<int> whole(-100000, 100000);
    for (int i = 0; i < 200000; ++i) {
        values.push_back(wide(random));
        values.push_back(whole(random) + 0.5);  // exact halves
        values.push_back(std::nextafter(whole(random) + 0.5, 0.0));
    }
    for (const double v : values) {
        ASSERT_EQ(detail::roundHalfAwayFromZero(v), std::lround(v)) << std::hexfloat << v;
    }
}

TEST(PixelKernels, CompositeAndNarrowingAreTheSameOnEveryPath) {
    std::mt19937 rng(7);
    for (int trial = 0; trial < 200; ++trial) {
        const size_t n = 1 + rng() % 300;  // pixels
        const auto s0 = randomBytes<uint16_t>(rng, n * 4, 65280);
        const auto alpha = randomBytes<uint8_t>(rng, n * 4, 255);
        const auto face = randomBytes<uint8_t>(rng, n * 4, 255);
        const size_t begin = rng() % (n * 4);
        const size_t end = begin + rng() % (n * 4 - begin + 1);
        std::vector<uint8_t> composited = face;
        std::vector<uint8_t> narrowed(n * 4, 1);
        detail::compositeRow(Simd::Scalar, s0.data(), alpha.data(), begin, end, composited.data());
        detail::mouthBytes(Simd::Scalar, s0.data(), alpha.data(), n, narrowed.data());
        for (Simd simd : supportedPaths()) {
            std::vector<uint8_t> c = face;
            std::vector<uint8_t> m(n * 4, 1);
            detail::compositeRow(simd, s0.data(), alpha.data(), begin, end, c.data());
            detail::mouthBytes(simd, s0.data(), alpha.data(), n, m.data());
            ASSERT_EQ(c, composited) << simdName(simd) << " trial " << trial;
            ASSERT_EQ(m, narrowed) << simdName(simd) << " trial " << trial;
            std::vector<uint8_t> all(n * 4, 1), allScalar(n * 4, 2);
            detail::sampleBytes(Simd::Scalar, s0.data(), n, allScalar.data());
            detail::sampleBytes(simd, s0.data(), n, all.data());
            ASSERT_EQ(all, allScalar) << simdName(simd) << " trial " << trial;
        }
    }
    // the scalar arithmetic itself, on values worked by hand
    const uint16_t a[4] = {100 * 256, 255 * 256, 0, 65280};
    const uint8_t alphaHalf[4] = {255, 0, 128, 0};
    uint8_t under[4] = {0, 77, 0, 200};
    detail::compositeRow(Simd::Scalar, a, alphaHalf, 0, 4, under);
    EXPECT_EQ(under[0], 100);  // opaque: the mouth
    EXPECT_EQ(under[1], 77);   // transparent: the face
    EXPECT_EQ(under[2], 0);    // half of 0 and 0
    uint8_t narrow[16];
    detail::mouthBytes(Simd::Scalar, a, alphaHalf, 1, narrow);
    EXPECT_EQ(narrow[0], 100);
    EXPECT_EQ(narrow[1], 255);
    EXPECT_EQ(narrow[3], 255) << "A is the mask's α, not the sample's";
    detail::sampleBytes(Simd::Scalar, a, 1, narrow);
    EXPECT_EQ(narrow[0], 100);
    EXPECT_EQ(narrow[3], 255) << "A is the sample's";
    const uint16_t half[4] = {127, 128, 383, 384};  // rounded half up
    detail::sampleBytes(Simd::Scalar, half, 1, narrow);
    EXPECT_EQ(std::vector<int>(narrow, narrow + 4), (std::vector<int>{0, 1, 1, 2}));
    EXPECT_EQ(under[3], 200);
}

TEST(PixelKernels, EveryPathRendersTheSameFrames) {
    // a crop whose width is not a multiple of the 8-pixel cell, so spans end inside cells
    const ImageBase base =
        test::makeSyntheticBase(test::shippedTables(), {150, 140, 11, 23, 117, 91});
    const VisemeTrack track =
        buildVisemeTrack(test::phonesOf("p a ɾ t i d ʊ ʃ u"), test::shippedTables());
    std::vector<Pose> poses;
    for (double t = 0; t <= track.endMs; t += 9) {
        poses.push_back(poseAt(track, base, t));
    }
    // a held pose (drawn from the key image without a warp)
    poses.push_back(poseBetween(base, 3, 3, 0.5));
    // and a pose whose anchors are far off, so the warp samples past every edge of the images
    Pose far = poses[poses.size() / 2];
    for (auto& a : far.anchors) {
        a = {a.x * 3 - 150, a.y * 2.5 - 90};
    }
    poses.push_back(far);
    Renderer reference(base, Simd::Scalar);
    ASSERT_EQ(reference.simd(), Simd::Scalar);
    RgbaImage expectedFrame;
    RgbaImage expectedMouth;
    for (Simd simd : supportedPaths()) {
        Renderer renderer(base, simd);
        ASSERT_EQ(renderer.simd(), simd);
        RgbaImage frame;
        RgbaImage mouth;
        for (size_t i = 0; i < poses.size(); ++i) {
            reference.renderFrame(poses[i], expectedFrame);
            reference.renderMouth(poses[i], expectedMouth);
            renderer.renderFrame(poses[i], frame);
            renderer.renderMouth(poses[i], mouth);
            ASSERT_EQ(frame.pixels, expectedFrame.pixels) << simdName(simd) << " pose " << i;
            ASSERT_EQ(mouth.pixels, expectedMouth.pixels) << simdName(simd) << " pose " << i;
        }
    }
}

// A held pose is drawn straight from its key image; it must be what the warp gives for it.
TEST(Renderer, AHeldPoseIsItsKeyImageAsTheWarpWouldDrawIt) {
    const ImageBase base =
        test::makeSyntheticBase(test::shippedTables(), {150, 140, 11, 23, 117, 91});
    for (VisemeId v : {VisemeId{0}, VisemeId{5}, VisemeId{20}}) {
        const Pose held = poseBetween(base, v, v, 0);
        Pose warped = held;
        for (auto& a : warped.anchors) {
            a.x += 1e-9;  // not equal, so the renderer fits and evaluates the warp
        }
        Renderer renderer(base);
        RgbaImage direct;
        RgbaImage throughTheWarp;
        renderer.renderFrame(held, direct);
        renderer.renderFrame(warped, throughTheWarp);
        EXPECT_EQ(direct.pixels, throughTheWarp.pixels) << v;
    }
}

}  // namespace
}  // namespace rosto::synth
