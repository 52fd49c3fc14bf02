// The check that a session's mouths move (movement_check.hpp).

#include "movement_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "rosto/photo_builder/session.hpp"

namespace rosto::photo_builder {

namespace {

// One picture given twice: dlib's points agree to well under a pixel and the pixels to under a
// level (a second exposure of a person holding still differs by the sensor's noise, several
// levels, and by the head's movement).
constexpr double kSameShape = 0.01;   // of the eyes' distance, the mouth's points at most
constexpr double kSamePicture = 1.0;  // mean |difference| over the lips, in levels of 255
constexpr double kUnmoved = 0.03;     // the mouth's points, of the eyes' distance: no articulation
constexpr double kOpenMore = 0.08;    // [a]'s lips further apart than [p1]'s, eye distances
constexpr double kNarrower = 0.92;    // [u]'s mouth width at most this much of [i1]'s

// How far the mouth's 20 points (iBUG 49-68) of two photos are apart at most, in eye distances.
double shapeShift(const Landmarks& a, const Landmarks& b, double iod) {
    double worst = 0;
    for (size_t i = 48; i < 68; ++i) {
        worst = std::max(worst, std::hypot(a[i].x - b[i].x, a[i].y - b[i].y));
    }
    return worst / iod;
}

// The mean absolute difference of two pictures of the working region over the box around the
// base face's lips.
double pixelDifference(const synth::RgbaImage& a, const synth::RgbaImage& b, const Box& lips) {
    double sum = 0;
    long count = 0;
    for (int y = lips.y; y < lips.y + lips.h; ++y) {
        for (int x = lips.x; x < lips.x + lips.w; ++x) {
            for (int c = 0; c < 3; ++c) {
                sum += std::abs(int(a.at(x, y)[c]) - int(b.at(x, y)[c]));
                ++count;
            }
        }
    }
    return count > 0 ? sum / double(count) : 0;
}

// How far the mouth opens, in eye distances: the outer lips' centres apart (iBUG 52, 58) and the
// chin (9) as low as it is, on the base face's frame. The outer lips, for the inner ones are
// lost in the shadow of a slightly open mouth.
double opening(const Landmarks& f, double iod) {
    return (f[57].y - f[51].y + f[8].y) / iod;
}

double mouthWidth(const Landmarks& f, double iod) {
    return std::hypot(f[54].x - f[48].x, f[54].y - f[48].y) / iod;
}

// [a] must open more than [p1], [u] be narrower than [i1]: an error on the first when not (both
// photos usable and neither already the same picture as another).
template <typename Usable>
void checkArticulations(double iod, const std::vector<Registered>& registered,
                        const std::vector<std::string>& sameAs, Usable usable,
                        const synth::PhoneticTables& tables, BuildReport& report) {
    const auto photo = [&](size_t v) -> PhotoReport& { return report.photos[v + 1]; };
    const auto pair = [&](const char* first, const char* second) {
        const auto f = tables.findViseme(first), s = tables.findViseme(second);
        if (!f || !s || !usable(size_t(*f)) || !usable(size_t(*s)) || !sameAs[size_t(*f)].empty() ||
            !sameAs[size_t(*s)].empty()) {
            return std::pair<const Landmarks*, const Landmarks*>{nullptr, nullptr};
        }
        return std::pair{&registered[size_t(*f)].points, &registered[size_t(*s)].points};
    };
    if (const auto [a, p] = pair("a", "p1"); a != nullptr) {
        const double open = opening(*a, iod), closed = opening(*p, iod);
        if (open - closed < kOpenMore) {
            add(photo(size_t(*tables.findViseme("a"))), Severity::Error,
                format("<a> opens the mouth no further than <p1> (by %.2f eye distances, lips and "
                       "chin; at least %.2f): for [a] the jaw drops, for [p] the lips close",
                       open - closed, kOpenMore));
        }
    }
    if (const auto [u, i] = pair("u", "i1"); u != nullptr) {
        const double rounded = mouthWidth(*u, iod), spread = mouthWidth(*i, iod);
        if (rounded > kNarrower * spread) {
            add(photo(size_t(*tables.findViseme("u"))), Severity::Error,
                format("<u> is not narrower than <i1> (mouth %.2f against %.2f eye distances "
                       "wide): for [u] the lips round and protrude, for [i] they spread",
                       rounded, spread));
        }
    }
}

}  // namespace

void checkMovement(const RestMouth& rest, const std::vector<Registered>& registered,
                   const synth::PhoneticTables& tables, BuildReport& report) {
    const size_t n = registered.size();
    if (rest.iod <= 0 || report.photos.size() < n + 1 || rest.regionImage.width != rest.region.w ||
        rest.regionImage.height != rest.region.h) {
        return;
    }
    double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
    for (size_t i = 48; i < 60; ++i) {
        x0 = std::min(x0, rest.face[i].x), y0 = std::min(y0, rest.face[i].y);
        x1 = std::max(x1, rest.face[i].x), y1 = std::max(y1, rest.face[i].y);
    }
    const double margin = 0.15 * rest.iod;
    const Box lips = clampedBox(x0 - margin - rest.region.x, y0 - margin - rest.region.y,
                                x1 + margin - rest.region.x, y1 + margin - rest.region.y,
                                rest.region.w, rest.region.h);
    const auto restViseme = static_cast<size_t>(tables.restViseme());
    const auto usable = [&](size_t v) {
        return v != restViseme && registered[v].ok && registered[v].region.width == rest.region.w &&
               registered[v].region.height == rest.region.h;
    };
    const auto photo = [&](size_t v) -> PhotoReport& { return report.photos[v + 1]; };
    const auto same = [&](const Landmarks& a, const synth::RgbaImage& ai, const Landmarks& b,
                          const synth::RgbaImage& bi) {
        return shapeShift(a, b, rest.iod) < kSameShape &&
               pixelDifference(ai, bi, lips) < kSamePicture;
    };
    // What each viseme's mouth is the same picture as ("" if its own); and those that did not move
    std::vector<std::string> sameAs(n);
    std::string named;
    size_t articulated = 0, unmoved = 0;
    for (size_t v = 0; v < n; ++v) {
        if (!usable(v)) {
            continue;
        }
        ++articulated;
        const Registered& g = registered[v];
        if (same(g.points, g.region, rest.face, rest.regionImage)) {
            sameAs[v] = "the base face's (" + report.photos[0].file + ")";
        }
        for (size_t w = 0; w < v && sameAs[v].empty(); ++w) {
            if (usable(w) && same(g.points, g.region, registered[w].points, registered[w].region)) {
                sameAs[v] = photo(w).role + "'s (" + photo(w).file + ")";
            }
        }
        if (!sameAs[v].empty() || shapeShift(g.points, rest.face, rest.iod) < kUnmoved) {
            ++unmoved;
            named += (named.empty() ? "" : ", ") + photo(v).role;
        }
    }
    if (articulated >= 8 && 2 * unmoved >= articulated) {
        report.general.push_back(
            {Severity::Error,
             "nothing moves in this session: " + std::to_string(unmoved) + " of " +
                 std::to_string(articulated) +
                 " viseme photos show the base face's mouth or another photo's, or a mouth that "
                 "did not move (" +
                 named +
                 "). Each photo must be its own shot of the person holding that viseme "
                 "(rosto capture-guide)"});
        return;
    }
    for (size_t v = 0; v < n; ++v) {
        if (!sameAs[v].empty()) {
            add(photo(v), Severity::Error,
                "the same picture as " + sameAs[v] +
                    " in the mouth: this viseme's photo must be a shot of its own");
        }
    }
    checkArticulations(rest.iod, registered, sameAs, usable, tables, report);
}

}  // namespace rosto::photo_builder
