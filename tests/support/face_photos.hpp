#pragma once

// Real-face test material: the shared test portrait when it is there, and photos made from it by
// known geometric transforms.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>

#include "rosto/synth/image.hpp"

namespace rosto::test {

inline constexpr const char* kNoSharedFace =
    "needs ../shared/testdata/faces/luciano.png (the shared test portrait)";

inline std::optional<std::filesystem::path> sharedFace(const char* name) {
    const std::filesystem::path file =
        std::filesystem::path(ROSTO_SHARED_TESTDATA_DIR) / "faces" / name;
    if (!std::filesystem::exists(file)) {
        return std::nullopt;
    }
    return file;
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

// Bilinear sample, edge pixels repeated outside.
inline void sampleBilinear(const synth::RgbaImage& image, synth::Point2 p, uint8_t* out) {
    const double x = std::clamp(p.x, 0.0, image.width - 1.0);
    const double y = std::clamp(p.y, 0.0, image.height - 1.0);
    const int x0 = std::min(static_cast<int>(x), image.width - 2 < 0 ? 0 : image.width - 2);
    const int y0 = std::min(static_cast<int>(y), image.height - 2 < 0 ? 0 : image.height - 2);
    const int x1 = std::min(x0 + 1, image.width - 1);
    const int y1 = std::min(y0 + 1, image.height - 1);
    const double fx = x - x0;
    const double fy = y - y0;
    for (int c = 0; c < 4; ++c) {
        const double top = image.at(x0, y0)[c] * (1 - fx) + image.at(x1, y0)[c] * fx;
        const double bottom = image.at(x0, y1)[c] * (1 - fx) + image.at(x1, y1)[c] * fx;
        out[c] = static_cast<uint8_t>(std::lround(top * (1 - fy) + bottom * fy));
    }
}

// `image` moved by `t` onto a w x h canvas (each output pixel sampled at t⁻¹ of its position).
inline synth::RgbaImage transformed(const synth::RgbaImage& image, const Similarity& t, int w,
                                    int h) {
    synth::RgbaImage out(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            sampleBilinear(image, t.inverse({static_cast<double>(x), static_cast<double>(y)}),
                           out.at(x, y));
        }
    }
    return out;
}

}  // namespace rosto::test
