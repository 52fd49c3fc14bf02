#pragma once

// Real-face test material: the CC0 test portrait of tests/data/faces/, and photos made from it by
// known geometric transforms.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>

#include "rosto/synth/image.hpp"
#include "rosto/synth/resample.hpp"

namespace rosto::test {

// A face of the repository's test material (tests/data/faces/README.md says whose, and under
// which licence).
inline std::filesystem::path testFace(const char* name) {
    return std::filesystem::path(ROSTO_TEST_DATA_DIR) / "faces" / name;
}

// p → scale · R(degrees) · p + (dx, dy), about the origin.
struct Similarity {
    double degrees = 0;
    double scale = 1;
    double dx = 0, dy = 0;
    synth::Point2 operator()(synth::Point2 p) const {
        const double a = degrees * M_PI / 180;
        return {scale * (std::cos(a) * p.x - std::sin(a) * p.y) + dx,
                scale * (std::sin(a) * p.x + std::cos(a) * p.y) + dy};
    }
    synth::Point2 inverse(synth::Point2 q) const {
        const double a = -degrees * M_PI / 180;
        const double x = (q.x - dx) / scale;
        const double y = (q.y - dy) / scale;
        return {std::cos(a) * x - std::sin(a) * y, std::sin(a) * x + std::cos(a) * y};
    }
};

// `image` moved by `t` onto a w x h canvas (each output pixel sampled at t⁻¹ of its position).
inline synth::RgbaImage transformed(const synth::RgbaImage& image, const Similarity& t, int w,
                                    int h) {
    synth::RgbaImage out(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            synth::sampleBilinear(
                image, t.inverse({static_cast<double>(x), static_cast<double>(y)}), out.at(x, y));
        }
    }
    return out;
}

}  // namespace rosto::test
