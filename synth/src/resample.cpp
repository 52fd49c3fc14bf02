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

RgbaImage cropOf(const RgbaImage& image, int x, int y, int w, int h) {
    RgbaImage out(w, h);
    for (int row = 0; row < h; ++row) {
        std::memcpy(out.at(0, row), image.at(x, y + row), static_cast<size_t>(w) * 4);
    }
    return out;
}

}  // namespace rosto::synth
