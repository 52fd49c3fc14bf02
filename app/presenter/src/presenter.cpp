// The built-in presenter's image base: the face drawn for every posture at the size asked for,
// cropped to the mouth-and-chin box, with the anchors and the mask taken from the same geometry.

#include "rosto/presenter/presenter.hpp"

#include <algorithm>
#include <cmath>

#include "cairo_image.hpp"
#include "face_drawing.hpp"
#include "rosto/synth/mask.hpp"
#include "rosto/synth/rbf_warp.hpp"
#include "rosto/synth/resample.hpp"

namespace rosto::presenter {

namespace {

constexpr double kPi = 3.14159265358979323846;

synth::RgbaImage render(const Posture& posture, bool eyesClosed, const PresenterSize& size) {
    const Surface surface = makeSurface(size.faceWidth(), size.faceHeight());
    {
        const Context cr = makeContext(surface.get());
        cairo_scale(cr.get(), size.faceWidth() / kDesignWidth, size.faceHeight() / kDesignHeight);
        drawFace(cr.get(), posture, eyesClosed);  // the backdrop makes every pixel opaque
    }
    return toImage(surface.get());
}

// The key image's alpha marks the mouth's opening, 0 inside and 255 outside (antialiased), so
// that the renderer can dissolve the inside of the mouth faster than the skin.
void markOpening(synth::RgbaImage& key, const Posture& posture, const PresenterSize& size) {
    const Surface mask = makeSurface(key.width, key.height, CAIRO_FORMAT_A8);
    {
        const Context cr = makeContext(mask.get());
        cairo_translate(cr.get(), -size.cropX(), -size.cropY());
        cairo_scale(cr.get(), size.faceWidth() / kDesignWidth, size.faceHeight() / kDesignHeight);
        cairo_set_source_rgba(cr.get(), 0, 0, 0, 1);
        fillOpening(cr.get(), posture);
    }
    cairo_surface_flush(mask.get());
    const unsigned char* data = cairo_image_surface_get_data(mask.get());
    const int stride = cairo_image_surface_get_stride(mask.get());
    for (int y = 0; y < key.height; ++y) {
        for (int x = 0; x < key.width; ++x) {
            key.at(x, y)[3] =
                static_cast<uint8_t>(255 - data[static_cast<ptrdiff_t>(y) * stride + x]);
        }
    }
}

synth::Contour ellipse(double cx, double cy, double rx, double ry) {
    synth::Contour c;
    for (int i = 0; i < 128; ++i) {
        const double a = 2 * kPi * i / 128;
        c.push_back({cx + rx * std::cos(a), cy + ry * std::sin(a)});
    }
    return c;
}

// A key image's anchors for `p`, in the order of the base's anchor names (makePresenter).
std::vector<synth::Point2> anchorsOf(const Posture& p, const PresenterSize& size) {
    const double s = size.scale;
    const double ox = size.cropX();
    const double oy = size.cropY();
    const MouthGeometry g = mouthGeometry(p);
    const auto at = [&](double x, double y) { return synth::Point2{x * s - ox, y * s - oy}; };
    // P3 is the presenter's right corner: the image's left.
    std::vector<synth::Point2> anchors = {at(g.centreX, g.upperOuterY),
                                          at(g.centreX, g.lowerOuterY),
                                          at(g.centreX - g.halfWidth, g.cornerY),
                                          at(g.centreX + g.halfWidth, g.cornerY),
                                          at(g.centreX, g.chinY),
                                          at(kCentreX - 80, jawOutlineY(kCentreX - 80, g.jawDrop)),
                                          at(kCentreX + 80, jawOutlineY(kCentreX + 80, g.jawDrop))};
    for (const double dx : {-120.0, 120.0, -40.0, 40.0}) {
        anchors.push_back(at(kCentreX + dx, jawOutlineY(kCentreX + dx, g.jawDrop)));
    }
    const auto addInnerPair = [&](synth::Point2 top, synth::Point2 bottom) {
        const auto [upper, lower] = synth::keptApart(top, bottom, 2.0);
        anchors.push_back(at(upper.x, upper.y));
        anchors.push_back(at(lower.x, lower.y));
    };
    addInnerPair({g.centreX, g.upperInnerY}, {g.centreX, g.lowerInnerY});
    for (const double u : {-0.5, 0.5}) {
        addInnerPair(innerLipPoint(p, u, true), innerLipPoint(p, u, false));
    }
    for (const double u : {-0.5, 0.5}) {
        for (const bool upper : {true, false}) {
            const synth::Point2 q = outerLipPoint(p, u, upper);
            anchors.push_back(at(q.x, q.y));
        }
    }
    for (const synth::Point2 c : {synth::Point2{kCentreX - kCollarHalfWidth, kCollarTopY},
                                  synth::Point2{kCentreX, kCollarTopY + 6},
                                  synth::Point2{kCentreX + kCollarHalfWidth, kCollarTopY}}) {
        anchors.push_back(at(c.x, c.y));
    }
    for (const double dx : {-38.0, -25.0, -13.0, 12.0, 25.0, 37.0}) {  // as measured
        anchors.push_back(at(kCentreX + dx, kCollarTopY));
    }
    for (const synth::Point2 n : kNostrils) {
        anchors.push_back(at(n.x, n.y));
    }
    const double w = size.cropWidth() - 1;
    const double h = size.cropHeight() - 1;
    for (const synth::Point2 e :
         {synth::Point2{0, 0}, synth::Point2{w, 0}, synth::Point2{0, h * 0.55},
          synth::Point2{w, h * 0.55}, synth::Point2{0, h}, synth::Point2{w, h}}) {
        anchors.push_back(e);
    }
    return anchors;
}

}  // namespace

int PresenterSize::scaled(double designPixels) const {
    return static_cast<int>(std::lround(designPixels * scale));
}

PresenterSize PresenterSize::fitting(int width, int height) {
    const double scale = std::min(width / kDesignWidth, height / kDesignHeight);
    return {std::max(0.25, std::floor(scale * 1000) / 1000)};
}

synth::ImageBase makePresenter(const synth::PhoneticTables& tables,
                               const std::vector<Posture>& postures, const PresenterSize& size) {
    const double s = size.scale;
    synth::ImageBase base;
    base.presenter = "Ana (built-in presenter)";
    base.source = "drawn by rosto make-presenter from config/presenter/postures.txt";
    base.consent = "Synthetic face drawn by program; no real person is depicted. CC0 1.0.";
    // Ana is a woman: eSpeak NG's female3 variant of pt-br, median F0 about 206 Hz (the default
    // voice is about 100 Hz), in the usual female range of 165-255 Hz.
    base.voice = {"f3", -1};
    // P1-P5 of the method; J1-J6 on the jaw outline, which moves with the jaw; C1-C9 fixed on the
    // collar's top edge (C2 just inside it) and E1-E6 on the crop's border, so that the warp
    // leaves the collar and the edges where they are (a collar dragged along by the chin shows
    // twice once dissolved). I1-I6 on the inner lip contour, at the centre and half-way to each
    // corner, keep the opening's edges in place while it grows or shrinks (on a closed mouth each
    // pair is kept 2 px apart: one place would make the warp singular). L1-L4 on the outer lip
    // contour half-way to each corner (L1 upper, L2 lower on the image's left; L3, L4 on its
    // right) put the vermilion's edge of both key images on one line, where P1-P4 alone left two
    // upper-lip and two lower-lip outlines half-way through a transition. N1, N2 fixed on the
    // nostrils, which the nose keeps still: without them the warps of the two key images moved
    // them apart and a transition showed two pairs of nostrils.
    base.anchorNames = {"P1", "P2", "P3", "P4", "P5", "J1", "J2", "J3", "J4", "J5",
                        "J6", "I1", "I2", "I3", "I4", "I5", "I6", "L1", "L2", "L3",
                        "L4", "C1", "C2", "C3", "C4", "C5", "C6", "C7", "C8", "C9",
                        "N1", "N2", "E1", "E2", "E3", "E4", "E5", "E6"};
    base.cropX = size.cropX();
    base.cropY = size.cropY();
    base.face = render(postures[tables.restViseme()], false, size);
    const synth::RgbaImage closed = render(postures[tables.restViseme()], true, size);
    base.eyesX = size.scaled(150);
    base.eyesY = size.scaled(330);
    base.eyesClosed =
        synth::cropOf(closed, base.eyesX, base.eyesY, size.scaled(300), size.scaled(95));
    // The mask covers mouth, jaw and chin: everything a posture changes lies inside CI.
    const double cx = size.cropWidth() / 2.0;
    base.mask = synth::buildMask(size.cropWidth(), size.cropHeight(),
                                 ellipse(cx, 128 * s, 104 * s, 102 * s),
                                 ellipse(cx, 127 * s, 124 * s, 122 * s));
    for (synth::VisemeId v = 0; v < static_cast<synth::VisemeId>(tables.visemes().size()); ++v) {
        const Posture& p = postures[v];
        synth::MouthImage m;
        m.image = synth::cropOf(render(p, false, size), size.cropX(), size.cropY(),
                                size.cropWidth(), size.cropHeight());
        markOpening(m.image, p, size);
        m.anchors = anchorsOf(p, size);
        base.mouths.push_back(std::move(m));
    }
    return base;
}

}  // namespace rosto::presenter
