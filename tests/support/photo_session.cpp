#include "support/photo_session.hpp"

#include <cmath>
#include <cstdio>

#include "rosto/synth/png_io.hpp"
#include "rosto/synth/rbf_warp.hpp"

namespace rosto::test {

namespace {

using synth::Point2;

Point2 plus(Point2 a, Point2 d, double k = 1) {
    return {a.x + k * d.x, a.y + k * d.y};
}

}  // namespace

synth::RgbaImage withMouthOf(const synth::RgbaImage& portrait, const photo_builder::Landmarks& f,
                             const synth::ImageBase& shapes, synth::VisemeId v,
                             synth::VisemeId rest) {
    const auto& a = shapes.mouths[static_cast<size_t>(v)].anchors;
    const auto& r = shapes.mouths[static_cast<size_t>(rest)].anchors;
    const double scale = (f[54].x - f[48].x) / (r[3].x - r[2].x);
    const auto delta = [&](size_t k) {
        return Point2{(a[k].x - r[k].x) * scale, (a[k].y - r[k].y) * scale};
    };
    const Point2 up = delta(0), down = delta(1), right = delta(2), left = delta(3), chin = delta(4),
                 jawRight = delta(5), jawLeft = delta(6);
    const auto mix = [](Point2 p, Point2 q, double k) {
        return Point2{p.x * (1 - k) + q.x * k, p.y * (1 - k) + q.y * k};
    };
    // Where each moved landmark goes (target) from where it is (source).
    std::vector<Point2> source, target;
    const auto move = [&](size_t i, Point2 d) {
        source.push_back(f[i]);
        target.push_back(plus(f[i], d));
    };
    move(48, right);
    move(54, left);
    move(51, up);
    move(50, mix(up, right, 0.35));
    move(52, mix(up, left, 0.35));
    move(49, mix(up, right, 0.7));
    move(53, mix(up, left, 0.7));
    move(57, down);
    move(58, mix(down, right, 0.35));
    move(56, mix(down, left, 0.35));
    move(59, mix(down, right, 0.7));
    move(55, mix(down, left, 0.7));
    move(8, chin);
    move(7, mix(chin, jawRight, 0.5));
    move(9, mix(chin, jawLeft, 0.5));
    move(6, jawRight);
    move(10, jawLeft);
    for (const size_t i : {0u, 1u, 2u, 3u, 13u, 14u, 15u, 16u, 27u, 30u, 31u, 33u, 35u, 36u, 39u,
                           42u, 45u, 19u, 24u}) {
        move(i, {0, 0});
    }
    const double w = portrait.width - 1;
    const double h = portrait.height - 1;
    for (const Point2 p : {Point2{0, 0}, Point2{w, 0}, Point2{0, h}, Point2{w, h}, Point2{w / 2, 0},
                           Point2{w / 2, h}, Point2{0, h / 2}, Point2{w, h / 2}}) {
        source.push_back(p);
        target.push_back(p);
    }
    const auto back = synth::RbfWarp::fit(target, source);
    synth::RgbaImage out(portrait.width, portrait.height);
    for (int y = 0; y < out.height; ++y) {
        for (int x = 0; x < out.width; ++x) {
            synth::sampleBilinear(portrait, (*back)({double(x), double(y)}), out.at(x, y));
        }
    }
    return out;
}

Similarity headMovement(int i, int width, int height) {
    // Deterministic, different for each photo: golden-ratio steps through [-1, 1].
    const auto wave = [](double k) { return 2 * (k - std::floor(k)) - 1; };
    const double a = wave(i * 0.618034), b = wave(i * 0.414214 + 0.3), c = wave(i * 0.732051 + 0.6);
    const double degrees = 1.5 * a;
    const double scale = 1 + 0.015 * b;
    // About the image's centre.
    const double cx = width / 2.0, cy = height / 2.0;
    const double rad = degrees * M_PI / 180;
    const double dx = cx - scale * (std::cos(rad) * cx - std::sin(rad) * cy) + 3 * c;
    const double dy = cy - scale * (std::sin(rad) * cx + std::cos(rad) * cy) - 3 * a * b;
    return {degrees, scale, dx, dy};
}

void writeSession(const synth::RgbaImage& portrait, const photo_builder::Landmarks& points,
                  const synth::ImageBase& shapes, const synth::PhoneticTables& tables,
                  const std::filesystem::path& dir,
                  const std::function<void(synth::VisemeId, synth::RgbaImage&)>& edit) {
    std::filesystem::create_directories(dir);
    synth::writePng(dir / "base.png", portrait, synth::PngCompression::Fast);
    for (synth::VisemeId v = 0; v < static_cast<synth::VisemeId>(tables.visemes().size()); ++v) {
        const synth::RgbaImage mouth =
            withMouthOf(portrait, points, shapes, v, tables.restViseme());
        synth::RgbaImage photo =
            transformed(mouth, headMovement(v + 1, portrait.width, portrait.height), portrait.width,
                        portrait.height);
        if (edit) {
            edit(v, photo);
        }
        char name[16];
        std::snprintf(name, sizeof name, "%02d.png", tables.visemes()[v].index);
        synth::writePng(dir / name, photo, synth::PngCompression::Fast);
    }
}

}  // namespace rosto::test
