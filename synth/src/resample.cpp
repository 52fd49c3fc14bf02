#include "rosto/synth/resample.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "rosto/synth/detail/bilinear.hpp"

namespace rosto::synth {

bool sampleBilinear(const RgbaImage& image, Point2 p, uint8_t* out) {
    const bool inside = p.x >= 0 && p.y >= 0 && p.x <= image.width - 1 && p.y <= image.height - 1;
    const double x = std::clamp(std::isfinite(p.x) ? p.x : 0.0, 0.0, image.width - 1.0);
    const double y = std::clamp(std::isfinite(p.y) ? p.y : 0.0, 0.0, image.height - 1.0);
    const int x0 = static_cast<int>(x);
    const int y0 = static_cast<int>(y);
    const int x1 = std::min(x0 + 1, image.width - 1);
    const int y1 = std::min(y0 + 1, image.height - 1);
    const auto fx7 = static_cast<uint32_t>(std::lround((x - x0) * 128));
    const auto fy7 = static_cast<uint32_t>(std::lround((y - y0) * 128));
    uint16_t sample[4];
    detail::bilinear(image.at(0, y0), image.at(0, y1), x0 * 4, x1 * 4, fx7, fy7, sample);
    for (int c = 0; c < 4; ++c) {
        out[c] = static_cast<uint8_t>((sample[c] + 128) >> 8);
    }
    return inside;
}

bool sampleBicubic(const RgbaImage& image, Point2 p, uint8_t* out) {
    const bool inside = p.x >= 0 && p.y >= 0 && p.x <= image.width - 1 && p.y <= image.height - 1;
    const double x = std::clamp(std::isfinite(p.x) ? p.x : 0.0, 0.0, image.width - 1.0);
    const double y = std::clamp(std::isfinite(p.y) ? p.y : 0.0, 0.0, image.height - 1.0);
    const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
    const auto weights = [](double t, double* w) {  // Catmull-Rom at offsets -1, 0, 1, 2
        const double t2 = t * t, t3 = t2 * t;
        w[0] = 0.5 * (-t3 + 2 * t2 - t);
        w[1] = 0.5 * (3 * t3 - 5 * t2 + 2);
        w[2] = 0.5 * (-3 * t3 + 4 * t2 + t);
        w[3] = 0.5 * (t3 - t2);
    };
    double wx[4], wy[4];
    weights(x - x0, wx);
    weights(y - y0, wy);
    double sum[4] = {0, 0, 0, 0};
    for (int j = 0; j < 4; ++j) {
        const uint8_t* row = image.at(0, std::clamp(y0 - 1 + j, 0, image.height - 1));
        for (int i = 0; i < 4; ++i) {
            const uint8_t* q = row + std::clamp(x0 - 1 + i, 0, image.width - 1) * 4;
            const double w = wx[i] * wy[j];
            for (int c = 0; c < 4; ++c) {
                sum[c] += w * q[c];
            }
        }
    }
    for (int c = 0; c < 4; ++c) {
        out[c] = static_cast<uint8_t>(std::clamp(std::lround(sum[c]), 0L, 255L));
    }
    return inside;
}

void blendOver(RgbaImage& under, const RgbaImage& layer, int x, int y) {
    const int x0 = std::max(0, x), x1 = std::min(under.width, x + layer.width);
    const int y0 = std::max(0, y), y1 = std::min(under.height, y + layer.height);
    for (int row = y0; row < y1; ++row) {
        const uint8_t* l = layer.at(x0 - x, row - y);
        uint8_t* u = under.at(x0, row);
        for (int i = 0; i < (x1 - x0) * 4; i += 4) {
            const uint32_t a = l[i + 3];
            for (int c = 0; c < 3; ++c) {
                u[i + c] = static_cast<uint8_t>((l[i + c] * a + u[i + c] * (255 - a) + 127) / 255);
            }
            u[i + 3] = static_cast<uint8_t>(a + (u[i + 3] * (255 - a) + 127) / 255);
        }
    }
}

RgbaImage cropOf(const RgbaImage& image, int x, int y, int w, int h) {
    RgbaImage out(w, h);
    for (int row = 0; row < h; ++row) {
        std::memcpy(out.at(0, row), image.at(x, y + row), static_cast<size_t>(w) * 4);
    }
    return out;
}

}  // namespace rosto::synth
