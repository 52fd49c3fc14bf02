#pragma once

// A deterministic, procedurally drawn image base for tests and benchmarks: textured skin, a
// dark elliptical mouth whose opening and width vary by viseme, exact anchors and a mask built
// from two elliptical contours.

#include "rosto/synth/image_base.hpp"
#include "rosto/synth/mask.hpp"
#include "rosto/synth/phonetic_tables.hpp"

namespace rosto::test {

struct SyntheticBaseSize {
    int faceWidth = 720;
    int faceHeight = 960;
    int cropX = 200;
    int cropY = 560;
    int cropWidth = 320;
    int cropHeight = 280;
};

synth::ImageBase makeSyntheticBase(const synth::PhoneticTables& tables,
                                   const SyntheticBaseSize& size = {});

// An ellipse as a closed polygon of `points` vertices.
synth::Contour ellipseContour(double cx, double cy, double rx, double ry, int points = 96);

}  // namespace rosto::test
