#include "support/synthetic_base.hpp"

#include <algorithm>
#include <cmath>

namespace rosto::test {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Smooth deterministic texture so that warps and blends change pixels measurably.
uint8_t skin(int channel, int x, int y) {
    static constexpr double kBase[3] = {214, 168, 140};
    const double wave =
        12 * std::sin(x * 0.11 + channel) * std::cos(y * 0.07 - channel) + 0.02 * (x + y);
    return static_cast<uint8_t>(std::clamp(kBase[channel] + wave, 0.0, 255.0));
}

}  // namespace

synth::Contour ellipseContour(double cx, double cy, double rx, double ry, int points) {
    synth::Contour c;
    for (int i = 0; i < points; ++i) {
        const double a = 2 * kPi * i / points;
        c.push_back({cx + rx * std::cos(a), cy + ry * std::sin(a)});
    }
    return c;
}

synth::ImageBase makeSyntheticBase(const synth::PhoneticTables& tables,
                                   const SyntheticBaseSize& size) {
    synth::ImageBase base;
    base.presenter = "Synthetic test presenter";
    base.source = "tests/support/synthetic_base.cpp";
    base.consent = "procedurally generated; no person depicted";
    base.anchorNames = {"P1", "P2", "P3", "P4", "P5"};
    base.cropX = size.cropX;
    base.cropY = size.cropY;

    base.face = synth::RgbaImage(size.faceWidth, size.faceHeight);
    for (int y = 0; y < size.faceHeight; ++y) {
        for (int x = 0; x < size.faceWidth; ++x) {
            uint8_t* p = base.face.at(x, y);
            for (int c = 0; c < 3; ++c) {
                p[c] = skin(c, x, y);
            }
            p[3] = 255;
        }
    }

    const int w = size.cropWidth;
    const int h = size.cropHeight;
    const double cx = w / 2.0;
    const double cy = h * 0.38;
    base.mask = synth::buildMask(w, h, ellipseContour(cx, h * 0.5, w * 0.36, h * 0.36),
                                 ellipseContour(cx, h * 0.5, w * 0.49, h * 0.49));

    for (const auto& viseme : tables.visemes()) {
        const int k = viseme.index - 1;
        // Each viseme its own opening and width, so that any two differ.
        const double scale = h / 280.0;  // geometry drawn for a 280 px crop height
        const double open =
            scale * (viseme.visemeClass == synth::VisemeClass::Rest ? 2 : 3 + (k * 7) % 29);
        const double lip = 9 * scale;
        const double halfWidth = w * (0.17 + 0.004 * ((k * 5) % 13));
        const double chinY = h * 0.82 + open * 0.45;
        synth::MouthImage m;
        m.image = synth::RgbaImage(w, h);
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                uint8_t* p = m.image.at(x, y);
                const int fx = x + size.cropX;
                const int fy = y + size.cropY;
                const double dx = (x - cx) / halfWidth;
                const double lipOuter = dx * dx + std::pow((y - cy) / (open / 2 + lip), 2);
                const double cavity = dx * dx + std::pow((y - cy) / (open / 2 + 0.5 * scale), 2);
                for (int c = 0; c < 3; ++c) {
                    double v = skin(c, fx, fy);
                    if (lipOuter < 1) {
                        v = c == 0 ? 170 : c == 1 ? 80 : 85;
                    }
                    if (cavity < 1) {
                        v = 40 + 10 * c;
                    }
                    if (y > chinY) {
                        v *= 0.8;  // shadow below the chin line
                    }
                    p[c] = static_cast<uint8_t>(v);
                }
                p[3] = 255;
            }
        }
        m.anchors = {{cx, cy - open / 2 - lip},
                     {cx, cy + open / 2 + lip},
                     {cx - halfWidth, cy},
                     {cx + halfWidth, cy},
                     {cx, chinY}};
        base.mouths.push_back(std::move(m));
    }
    return base;
}

}  // namespace rosto::test
