// The posture model on a portrait's landmarks (portrait_geometry.hpp).

#include "portrait_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace rosto::photo_builder::portrait {

namespace {

// The built-in presenter's mouth, in its design pixels (mouth_drawing.cpp): the half width at
// rest, [a]'s lip opening and chin travel, how far the corners drop with the jaw, lip heights.
constexpr double kHalfWidth = 64;
constexpr double kAperture = 44;
constexpr double kJawDrop = 24;
constexpr double kCornerDrop = 4;
constexpr double kUpperLip = 12;
constexpr double kLowerLip = 15;

double bow(double u) {
    const double a = std::abs(u);
    return std::pow(std::max(0.0, 1 - u * u), 0.6) *
           (1 + 0.22 * std::exp(-std::pow((a - 0.3) / 0.15, 2)) -
            0.12 * std::exp(-std::pow(u / 0.1, 2)));
}

// How much of the jaw's drop each jaw-line point (0-based 3-13) takes: all at the chin (8),
// none at 3 and 13, where the jaw meets the cheek.
double jawShare(size_t i) {
    const double d = (static_cast<double>(i) - 8) / 5;
    return std::max(0.0, 1 - d * d);
}

}  // namespace

double MouthModel::envelope(double u) const {
    const double v = u / openHalf;
    return std::abs(v) >= 1 ? 0 : std::pow(1 - v * v, 0.55 + 0.5 * posture.round);
}

double MouthModel::upperInner(double u) const {
    const double t = std::clamp((u + 1) * 2, 0.0, 3.999);  // between the rest line's samples
    const auto i = static_cast<size_t>(t);
    const double line = restLine[i] + (restLine[i + 1] - restLine[i]) * (t - double(i));
    return line + cornerDrop * u * u - 0.25 * aperture * envelope(u);
}

double MouthModel::lowerInner(double u) const {
    return upperInner(u) + aperture * envelope(u);
}

synth::Point2 MouthModel::at(double u, double v) const {
    const double x = u * halfWidth;
    return {centre.x + across.x * x + down.x * v, centre.y + across.y * x + down.y * v};
}

void MouthModel::coordinates(synth::Point2 p, double& u, double& v) const {
    const double dx = p.x - centre.x, dy = p.y - centre.y;
    u = (dx * across.x + dy * across.y) / halfWidth;
    v = dx * down.x + dy * down.y;
}

MouthModel mouthModel(const Landmarks& f, const presenter::Posture& p,
                      const presenter::Posture& rest) {
    MouthModel m;
    m.posture = p;
    const synth::Point2 left = f[dlib68::kMouthLeft], right = f[dlib68::kMouthRight];
    m.centre = {(left.x + right.x) / 2, (left.y + right.y) / 2};
    m.restHalfWidth = std::max(1.0, std::hypot(right.x - left.x, right.y - left.y) / 2);
    m.across = {(right.x - left.x) / (2 * m.restHalfWidth),
                (right.y - left.y) / (2 * m.restHalfWidth)};
    m.down = {-m.across.y, m.across.x};
    m.scale = m.restHalfWidth / kHalfWidth;
    m.halfWidth = m.restHalfWidth * p.width / std::max(0.1, rest.width);
    m.aperture = kAperture * m.scale * std::max(0.0, p.aperture - rest.aperture);
    m.cornerDrop = kCornerDrop * m.scale * (p.jaw - rest.jaw);
    m.jawDrop = kJawDrop * m.scale * (p.jaw - rest.jaw);
    m.openHalf = 0.90 - 0.35 * p.round;
    // the rest line through the inner lips' corners and the middle of each pair above and below
    const auto mid = [&](size_t a, size_t b) {
        return synth::Point2{(f[a].x + f[b].x) / 2, (f[a].y + f[b].y) / 2};
    };
    using namespace dlib68;
    const synth::Point2 line[5] = {f[kInnerLeft], mid(kInnerUpper[0], kInnerLower[0]),
                                   mid(kInnerUpper[1], kInnerLower[1]),
                                   mid(kInnerUpper[2], kInnerLower[2]), f[kInnerRight]};
    for (size_t i = 0; i < 5; ++i) {
        const double dx = line[i].x - m.centre.x, dy = line[i].y - m.centre.y;
        m.restLine[i] = dx * m.down.x + dy * m.down.y;
    }
    return m;
}

Landmarks posed(const Landmarks& f, const presenter::Posture& p, const presenter::Posture& rest) {
    const MouthModel m = mouthModel(f, p, rest);
    const double tU = kUpperLip * m.scale * (p.round - rest.round) * 0.3;
    const double tL0 = kLowerLip * m.scale * (1 + 0.25 * rest.round) * (1 - 0.35 * rest.tuck);
    const double tL = kLowerLip * m.scale * (1 + 0.25 * p.round) * (1 - 0.35 * p.tuck) - tL0;
    Landmarks out = f;
    const auto move = [&](size_t i, auto dv) {
        const double dx = f[i].x - m.centre.x, dy = f[i].y - m.centre.y;
        const double u = (dx * m.across.x + dy * m.across.y) / m.restHalfWidth;  // at rest
        const double v = dx * m.down.x + dy * m.down.y;
        const double un = std::clamp(u, -1.0, 1.0);
        out[i] = m.at(u, v + m.cornerDrop * un * un + dv(un));
    };
    const auto upper = [&](double u) { return -0.25 * m.aperture * m.envelope(u); };
    const auto lower = [&](double u) { return 0.75 * m.aperture * m.envelope(u); };
    for (size_t i = 48; i <= 54; ++i) {  // the outer upper lip, corner to corner
        move(i, [&](double u) { return upper(u) - tU * bow(u); });
    }
    for (size_t i = 55; i <= 59; ++i) {  // the outer lower lip
        move(i, [&](double u) { return lower(u) + tL * std::sqrt(std::max(0.0, 1 - u * u)); });
    }
    for (size_t i = 60; i <= 64; ++i) {  // the inner upper lip, its corners included
        move(i, upper);
    }
    for (size_t i = 65; i <= 67; ++i) {
        move(i, lower);
    }
    for (size_t i = 3; i <= 13; ++i) {
        const double drop = m.jawDrop * jawShare(i);
        out[i] = {f[i].x + m.down.x * drop, f[i].y + m.down.y * drop};
    }
    return out;
}

}  // namespace rosto::photo_builder::portrait
