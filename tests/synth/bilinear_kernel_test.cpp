#include "rosto/synth/detail/bilinear.hpp"
#include "rosto/synth/resample.hpp"

#include <gtest/gtest.h>

#include <random>

namespace rosto::synth::detail {
namespace {

TEST(BilinearKernel, ScalarArithmeticIsTheExactWeightedSum) {
    const uint8_t row0[8] = {0, 100, 200, 255, 255, 0, 100, 50};
    const uint8_t row1[8] = {10, 20, 30, 40, 50, 60, 70, 80};
    uint16_t out[4];
    bilinearScalar(row0, row1, 0, 4, 0, 0, out);  // exactly the top-left tap
    EXPECT_EQ(out[0], 0 * 256);
    EXPECT_EQ(out[3], 255 * 256);
    bilinearScalar(row0, row1, 0, 4, 64, 64, out);  // the mean of the four taps
    EXPECT_EQ(out[0], (0 + 255 + 10 + 50) * 64);
    EXPECT_EQ(out[1], (100 + 0 + 20 + 60) * 64);
}

#if defined(ROSTO_X86_SIMD)
TEST(BilinearKernel, Sse2IsBitIdenticalToScalar) {
    std::mt19937 rng(1234);
    std::uniform_int_distribution<int> byte(0, 255);
    std::uniform_int_distribution<int> frac(0, 127);
    for (int trial = 0; trial < 200000; ++trial) {
        uint8_t row0[8];
        uint8_t row1[8];
        for (int i = 0; i < 8; ++i) {
            row0[i] = static_cast<uint8_t>(byte(rng));
            row1[i] = static_cast<uint8_t>(byte(rng));
        }
        // include the extremes, where packing could saturate
        if (trial % 7 == 0) {
            std::fill(row0, row0 + 8, uint8_t{255});
            std::fill(row1, row1 + 8, uint8_t{255});
        }
        const auto fx = static_cast<uint32_t>(trial % 11 == 0 ? 0 : frac(rng));
        const auto fy = static_cast<uint32_t>(trial % 13 == 0 ? 127 : frac(rng));
        uint16_t a[4];
        uint16_t b[4];
        bilinearScalar(row0, row1, 0, 4, fx, fy, a);
        bilinearSse2(row0, row1, 0, 4, fx, fy, b);
        ASSERT_EQ(std::vector<uint16_t>(a, a + 4), std::vector<uint16_t>(b, b + 4)) << trial;
    }
}
#endif

}  // namespace
}  // namespace rosto::synth::detail

namespace rosto::synth {
namespace {

// Any-position sampling: whole positions give the pixel, half-way gives the mean, and outside
// the nearest edge is repeated and reported.
TEST(SampleBilinear, PixelsMeansAndEdges) {
    RgbaImage image(3, 2);
    const uint8_t values[6] = {0, 100, 200, 50, 150, 250};
    for (int i = 0; i < 6; ++i) {
        uint8_t* p = image.at(i % 3, i / 3);
        p[0] = p[1] = p[2] = values[i], p[3] = 255;
    }
    uint8_t out[4];
    EXPECT_TRUE(sampleBilinear(image, {1, 1}, out));
    EXPECT_EQ(out[0], 150);
    EXPECT_TRUE(sampleBilinear(image, {0.5, 0}, out));
    EXPECT_EQ(out[0], 50);
    EXPECT_TRUE(sampleBilinear(image, {1.5, 0.5}, out));
    EXPECT_EQ(out[0], 175);  // (100 + 200 + 150 + 250) / 4
    EXPECT_TRUE(sampleBilinear(image, {2, 1}, out)) << "the last pixel's centre is inside";
    EXPECT_EQ(out[0], 250);
    EXPECT_FALSE(sampleBilinear(image, {-3, 0}, out));
    EXPECT_EQ(out[0], 0);
    EXPECT_FALSE(sampleBilinear(image, {7, 9}, out));
    EXPECT_EQ(out[0], 250);
    EXPECT_EQ(out[3], 255);
}

// Bicubic: whole positions give the pixel, a ramp is kept (Catmull-Rom reproduces straight
// lines), outside the edge is repeated; and half a pixel off, fine detail keeps more contrast
// than bilinear gives it (a bright line one pixel wide sampled half-way).
TEST(SampleBicubic, PixelsRampsEdgesAndDetail) {
    RgbaImage ramp(6, 1);
    for (int x = 0; x < 6; ++x) {
        uint8_t* p = ramp.at(x, 0);
        p[0] = p[1] = p[2] = static_cast<uint8_t>(40 * x), p[3] = 255;
    }
    uint8_t out[4];
    EXPECT_TRUE(sampleBicubic(ramp, {3, 0}, out));
    EXPECT_EQ(out[0], 120);
    EXPECT_TRUE(sampleBicubic(ramp, {2.25, 0}, out));
    EXPECT_EQ(out[0], 90);
    EXPECT_FALSE(sampleBicubic(ramp, {-2, 0}, out));
    EXPECT_EQ(out[0], 0);
    EXPECT_EQ(out[3], 255);

    RgbaImage line(7, 1);
    for (int x = 0; x < 7; ++x) {
        uint8_t* p = line.at(x, 0);
        p[0] = p[1] = p[2] = x == 3 ? 200 : 0, p[3] = 255;
    }
    uint8_t cubic[4], linear[4];
    sampleBicubic(line, {3.25, 0}, cubic);
    sampleBilinear(line, {3.25, 0}, linear);
    EXPECT_EQ(linear[0], 150);
    EXPECT_GT(cubic[0], linear[0] + 10);
}

}  // namespace
}  // namespace rosto::synth
