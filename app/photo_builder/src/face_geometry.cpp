#include "face_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "rosto/synth/rbf_warp.hpp"

namespace rosto::photo_builder::geometry {

namespace {

using synth::Point2;

double distance(Point2 a, Point2 b) {
    return std::hypot(a.x - b.x, a.y - b.y);
}

// Where the polyline through `face` points `indices` crosses the vertical line at x (the
// nearest vertex when it does not).
Point2 atX(const Landmarks& face, const std::vector<int>& indices, double x) {
    for (size_t i = 0; i + 1 < indices.size(); ++i) {
        const Point2 a = face[static_cast<size_t>(indices[i])];
        const Point2 b = face[static_cast<size_t>(indices[i + 1])];
        if ((a.x - x) * (b.x - x) <= 0 && a.x != b.x) {
            const double t = (x - a.x) / (b.x - a.x);
            return {x, a.y + t * (b.y - a.y)};
        }
    }
    Point2 best = face[static_cast<size_t>(indices[0])];
    for (const int i : indices) {
        if (std::abs(face[static_cast<size_t>(i)].x - x) < std::abs(best.x - x)) {
            best = face[static_cast<size_t>(i)];
        }
    }
    return best;
}

double cross(Point2 o, Point2 a, Point2 b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

}  // namespace

std::vector<Point2> mouthAnchors(const Landmarks& f) {
    const Point2 p3 = f[48];
    const Point2 p4 = f[54];
    const double mid = (p3.x + p4.x) / 2;
    const Point2 p1 = atX(f, {48, 49, 50, 51, 52, 53, 54}, mid);
    const Point2 p2 = atX(f, {54, 55, 56, 57, 58, 59, 48}, mid);
    // The chin's lowest point among the three central jaw points (J1, J2 are the next ones out,
    // so P5 never coincides with them).
    Point2 p5 = f[7];
    for (const size_t i : {8u, 9u}) {
        if (f[i].y > p5.y) {
            p5 = f[i];
        }
    }
    std::vector<Point2> anchors = {p1,    p2,    p3,    p4,    p5,    f[5],  f[11], f[49], f[50],
                                   f[52], f[53], f[55], f[56], f[58], f[59], f[6],  f[10]};
    // I1-I6: the inner lip contour, upper and lower, at the centre and half-way to each corner.
    // They keep the opening's edges in place while it grows or shrinks; on a closed mouth each
    // pair coincides, which would make the warp singular, so a pair is kept 2 px apart about
    // its midpoint (as the built-in presenter does).
    for (const auto& [upper, lower] : {std::pair{62, 66}, std::pair{61, 67}, std::pair{63, 65}}) {
        const auto [top, bottom] =
            synth::keptApart(f[static_cast<size_t>(upper)], f[static_cast<size_t>(lower)], 2.0);
        anchors.push_back(top);
        anchors.push_back(bottom);
    }
    return anchors;
}

std::vector<std::string> anchorNames() {
    return {"P1", "P2", "P3", "P4", "P5", "J1", "J2", "L1", "L2", "L3",
            "L4", "L5", "L6", "L7", "L8", "J3", "J4", "I1", "I2", "I3",
            "I4", "I5", "I6", "E1", "E2", "E3", "E4", "E5", "E6"};
}

std::vector<Point2> noseAnchors(const Landmarks& f) {
    return {f[31], f[33], f[35]};
}

std::vector<std::string> noseAnchorNames() {
    return {"N1", "N2", "N3"};
}

std::vector<Point2> borderAnchors(int cropWidth, int cropHeight) {
    const double w = cropWidth - 1;
    const double h = cropHeight - 1;
    return {{0, 0}, {w, 0}, {0, h * 0.55}, {w, h * 0.55}, {0, h}, {w, h}};
}

synth::Contour innerLipContour(const Landmarks& f) {
    constexpr size_t kFirst = 60, kCount = 8;
    // points per landmark: within 0.25 px of a finer curve for a mouth 140 px wide, 60 px open
    constexpr int kSteps = 8;
    const auto at = [&](size_t i) { return f[kFirst + i % kCount]; };
    synth::Contour c;
    for (size_t i = 0; i < kCount; ++i) {
        const Point2 p0 = at(i + kCount - 1), p1 = at(i), p2 = at(i + 1), p3 = at(i + 2);
        for (int k = 0; k < kSteps; ++k) {
            const double t = static_cast<double>(k) / kSteps, t2 = t * t, t3 = t2 * t;
            const auto blend = [&](double q0, double q1, double q2, double q3) {
                return 0.5 * (2 * q1 + (q2 - q0) * t + (2 * q0 - 5 * q1 + 4 * q2 - q3) * t2 +
                              (3 * q1 - q0 - 3 * q2 + q3) * t3);
            };
            c.push_back({blend(p0.x, p1.x, p2.x, p3.x), blend(p0.y, p1.y, p2.y, p3.y)});
        }
    }
    return c;
}

std::vector<Point2> mouthAndChin(const Landmarks& f) {
    std::vector<Point2> points;
    for (size_t i = 4; i <= 12; ++i) {
        points.push_back(f[i]);
    }
    for (size_t i = 48; i <= 59; ++i) {
        points.push_back(f[i]);
    }
    return points;
}

synth::Contour grownHull(const std::vector<Point2>& points, double margin) {
    std::vector<Point2> cloud;
    constexpr int kSides = 24;
    for (const Point2 p : points) {
        for (int k = 0; k < kSides; ++k) {
            const double a = 2 * M_PI * k / kSides;
            cloud.push_back({p.x + margin * std::cos(a), p.y + margin * std::sin(a)});
        }
    }
    // Andrew's monotone chain.
    std::sort(cloud.begin(), cloud.end(),
              [](Point2 a, Point2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    std::vector<Point2> hull(2 * cloud.size());
    size_t k = 0;
    for (size_t i = 0; i < cloud.size(); ++i) {
        while (k >= 2 && cross(hull[k - 2], hull[k - 1], cloud[i]) <= 0) {
            --k;
        }
        hull[k++] = cloud[i];
    }
    for (size_t i = cloud.size() - 1, t = k + 1; i > 0; --i) {
        while (k >= t && cross(hull[k - 2], hull[k - 1], cloud[i - 1]) <= 0) {
            --k;
        }
        hull[k++] = cloud[i - 1];
    }
    hull.resize(k > 0 ? k - 1 : 0);
    return hull;
}

double eyeOpening(const Landmarks& f) {
    const auto ratio = [&](size_t e) {  // points e..e+5 around one eye, e and e+3 its corners
        return (distance(f[e + 1], f[e + 5]) + distance(f[e + 2], f[e + 4])) /
               (2 * std::max(1e-9, distance(f[e], f[e + 3])));
    };
    return (ratio(36) + ratio(42)) / 2;
}

double interOcular(const Landmarks& f) {
    return distance(f[36], f[45]);
}

double eyeCentresApart(const Landmarks& f) {
    Point2 a{0, 0}, b{0, 0};
    for (size_t i = 0; i < 6; ++i) {
        a = {a.x + f[36 + i].x / 6, a.y + f[36 + i].y / 6};
        b = {b.x + f[42 + i].x / 6, b.y + f[42 + i].y / 6};
    }
    return distance(a, b);
}

std::optional<synth::SmileShape> smileOf(const Landmarks& neutral, const Landmarks& smiling) {
    const double iod = eyeCentresApart(neutral);
    if (!(iod > 0)) {
        return std::nullopt;
    }
    // a rise smaller than this is the landmarks' own scatter, not a smile
    constexpr double kLeastRise = 0.01;
    const Landmarks& n = neutral;
    const Landmarks& s = smiling;
    const double out = ((s[54].x - s[48].x) - (n[54].x - n[48].x)) / 2 / iod;
    const double up = ((n[48].y - s[48].y) + (n[54].y - s[54].y)) / 2 / iod;
    const double lids =
        ((n[40].y - s[40].y) + (n[41].y - s[41].y) + (n[46].y - s[46].y) + (n[47].y - s[47].y)) /
        4 / iod;
    if (!(up >= kLeastRise)) {
        return std::nullopt;
    }
    const auto held = [](double v) {
        return std::isfinite(v) ? std::clamp(v, 0.0, synth::kMaxSmileShift) : 0.0;
    };
    return synth::SmileShape{held(out), held(up), held(lids)};
}

}  // namespace rosto::photo_builder::geometry
