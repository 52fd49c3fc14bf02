#pragma once

// The built-in presenter: a face drawn with Cairo from an articulatory posture per viseme, so
// the product talks with no photo session. Anchors and the mask come from the same geometry that
// draws the mouth.

#include <vector>

#include "rosto/presenter/mouth_geometry.hpp"
#include "rosto/presenter/postures.hpp"
#include "rosto/synth/image_base.hpp"
#include "rosto/synth/phonetic_tables.hpp"

namespace rosto::presenter {

// The size the presenter is drawn at: its 600x800 design scaled by `scale` (the kiosk draws it
// at the size it is shown, never scaling a bitmap up). Crop and eye boxes scale with it.
struct PresenterSize {
    double scale = 1;

    int faceWidth() const { return scaled(600); }
    int faceHeight() const { return scaled(800); }
    int cropX() const { return scaled(176); }
    int cropY() const { return scaled(465); }
    int cropWidth() const { return scaled(248); }
    int cropHeight() const { return scaled(250); }
    int scaled(double designPixels) const;

    // The largest size whose face fits `width` x `height`; at least a quarter of the design.
    static PresenterSize fitting(int width, int height);
};

synth::ImageBase makePresenter(const synth::PhoneticTables& tables,
                               const std::vector<Posture>& postures,
                               const PresenterSize& size = {});

}  // namespace rosto::presenter
