#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rosto::synth {

// 8-bit RGBA, straight (not premultiplied) alpha, rows packed top to bottom.
struct RgbaImage {
    int width = 0;
    int height = 0;
    std::vector<uint8_t> pixels;  // width * height * 4

    RgbaImage() = default;
    RgbaImage(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h * 4, 0) {}
    uint8_t* at(int x, int y) { return &pixels[(static_cast<std::size_t>(y) * width + x) * 4]; }
    const uint8_t* at(int x, int y) const {
        return &pixels[(static_cast<std::size_t>(y) * width + x) * 4];
    }
    // Every pixel's alpha 255: for a key image whose alpha would otherwise be read as the mouth's
    // opening (docs/image-base.md).
    void makeOpaque() {
        for (std::size_t i = 3; i < pixels.size(); i += 4) {
            pixels[i] = 255;
        }
    }
};

// 8-bit single channel (the transparency mask: 255 = viseme fully visible).
struct GreyImage {
    int width = 0;
    int height = 0;
    std::vector<uint8_t> pixels;  // width * height

    GreyImage() = default;
    GreyImage(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h, 0) {}
    uint8_t& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
    uint8_t at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

struct Point2 {
    double x = 0;
    double y = 0;
    bool operator==(const Point2&) const = default;
};

}  // namespace rosto::synth
