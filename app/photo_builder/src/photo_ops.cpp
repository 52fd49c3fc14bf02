#include "photo_ops.hpp"

#include "rosto/synth/resample.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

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
            outside += !synth::sampleBicubic(source, p, out.at(x, y));
        }
    }
    return outside;
}

double laplacianVariance(const synth::RgbaImage& image, int x0, int y0, int w, int h,
                         const synth::GreyImage* weight) {
    const auto luma = [&](int x, int y) {
        const uint8_t* p = image.at(x, y);
        return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
    };
    double sum = 0;
    double sumSquares = 0;
    long n = 0;
    for (int y = std::max(1, y0); y < std::min(image.height - 1, y0 + h); ++y) {
        for (int x = std::max(1, x0); x < std::min(image.width - 1, x0 + w); ++x) {
            if (weight != nullptr && weight->at(x, y) != 255) {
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

double sharpness(const synth::RgbaImage& image, const synth::GreyImage& weight) {
    return laplacianVariance(image, 0, 0, image.width, image.height, &weight);
}

void markOpening(synth::RgbaImage& image, const synth::Contour& opening) {
    if (opening.size() < 3 || image.width <= 0) {
        return;
    }
    double y0 = opening[0].y, y1 = y0;
    for (const synth::Point2 p : opening) {
        y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
    // Scanlines, 4 per pixel row, each crossing the outline where synth::insideContour's even-odd
    // rule says (the same crossings); 4 samples per pixel along them. The work is the rows times
    // the edges plus the pixels covered, whatever the points (a hostile hand-points file may put
    // them anywhere).
    constexpr int kSamples = 4;
    const int top = std::max(0, static_cast<int>(std::floor(std::max(-1.0, y0))));
    const int bottom = std::min(image.height - 1, static_cast<int>(std::ceil(std::min(1e6, y1))));
    const double samplesPerRow = static_cast<double>(image.width) * kSamples;
    std::vector<uint8_t> covered(static_cast<size_t>(image.width));
    std::vector<double> crossings;
    for (int y = top; y <= bottom; ++y) {
        std::fill(covered.begin(), covered.end(), uint8_t{0});
        bool any = false;
        for (int sy = 0; sy < kSamples; ++sy) {
            const double ys = y - 0.5 + (sy + 0.5) / kSamples;
            crossings.clear();
            synth::forEachCrossing(opening, ys, [&](double x) { crossings.push_back(x); });
            std::sort(crossings.begin(), crossings.end());
            for (size_t k = 0; k + 1 < crossings.size(); k += 2) {
                // sample g of the row lies at g / 4 − 0.375, inside from crossing k up to k + 1
                const auto at = [&](double x) {
                    return static_cast<int>(
                        std::clamp(std::ceil((x + 0.375) * kSamples), 0.0, samplesPerRow));
                };
                for (int g = at(crossings[k]), end = at(crossings[k + 1]); g < end; ++g) {
                    ++covered[static_cast<size_t>(g / kSamples)];
                    any = true;
                }
            }
        }
        if (!any) {
            continue;
        }
        for (int x = 0; x < image.width; ++x) {
            uint8_t& a = image.at(x, y)[3];
            a = std::min(a, static_cast<uint8_t>(255 - (255 * covered[static_cast<size_t>(x)] + 8) /
                                                           (kSamples * kSamples)));
        }
    }
}

}  // namespace rosto::photo_builder::ops
