#include "photo_ops.hpp"

#include "rosto/synth/resample.hpp"

#include <algorithm>
#include <cmath>

namespace rosto::photo_builder::ops {

synth::RgbaImage shrink(const synth::RgbaImage& image, int factor) {
    if (factor <= 1) {
        return image;
    }
    const int w = std::max(1, image.width / factor);
    const int h = std::max(1, image.height / factor);
    synth::RgbaImage out(w, h);
    std::vector<uint32_t> sums(static_cast<size_t>(w) * 4);
    for (int y = 0; y < h; ++y) {
        std::fill(sums.begin(), sums.end(), 0u);
        for (int sy = y * factor; sy < std::min(image.height, (y + 1) * factor); ++sy) {
            const uint8_t* row = image.at(0, sy);
            for (int x = 0; x < w; ++x) {
                for (int sx = x * factor; sx < std::min(image.width, (x + 1) * factor); ++sx) {
                    for (int c = 0; c < 4; ++c) {
                        sums[static_cast<size_t>(x) * 4 + c] += row[sx * 4 + c];
                    }
                }
            }
        }
        for (int x = 0; x < w; ++x) {
            for (int c = 0; c < 4; ++c) {
                out.at(x, y)[c] = static_cast<uint8_t>(
                    (sums[static_cast<size_t>(x) * 4 + c] + factor * factor / 2) /
                    static_cast<uint32_t>(factor * factor));
            }
        }
    }
    return out;
}

synth::Point2 shrunkPoint(synth::Point2 p, int factor) {
    if (factor <= 1) {
        return p;
    }
    const double offset = (factor - 1) / 2.0;  // a block's centre, in full-size pixels
    return {(p.x - offset) / factor, (p.y - offset) / factor};
}

long resample(const synth::RgbaImage& source, const synth::RbfWarp& toSource, int x0, int y0, int w,
              int h, synth::RgbaImage& out) {
    out = synth::RgbaImage(w, h);
    long outside = 0;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const synth::Point2 p =
                toSource({static_cast<double>(x0 + x), static_cast<double>(y0 + y)});
            outside += !synth::sampleBilinear(source, p, out.at(x, y));
        }
    }
    return outside;
}

double sharpness(const synth::RgbaImage& image, const synth::GreyImage& weight) {
    const auto luma = [&](int x, int y) {
        const uint8_t* p = image.at(x, y);
        return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
    };
    double sum = 0;
    double sumSquares = 0;
    long n = 0;
    for (int y = 1; y + 1 < image.height; ++y) {
        for (int x = 1; x + 1 < image.width; ++x) {
            if (weight.at(x, y) != 255) {
                continue;
            }
            const double l =
                luma(x - 1, y) + luma(x + 1, y) + luma(x, y - 1) + luma(x, y + 1) - 4 * luma(x, y);
            sum += l;
            sumSquares += l * l;
            ++n;
        }
    }
    if (n == 0) {
        return 0;
    }
    const double mean = sum / static_cast<double>(n);
    return sumSquares / static_cast<double>(n) - mean * mean;
}

}  // namespace rosto::photo_builder::ops
