// One portrait into an image base (portrait.hpp): the checks, the visemes warped and their mouths
// filled in, the blink; then the same assembly as a session's.

#include "rosto/photo_builder/portrait.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include "build_steps.hpp"
#include "face_geometry.hpp"
#include "photo_ops.hpp"
#include "portrait_geometry.hpp"
#include "portrait_mouth.hpp"
#include "portrait_review.hpp"
#include "rosto/photo_builder/session.hpp"
#include "rosto/synth/mask.hpp"
#include "rosto/synth/resample.hpp"

namespace rosto::photo_builder {

namespace {

using synth::Point2;

constexpr double kSmallFace = 250;    // px between the outer eye corners, at full size
constexpr double kOpenMouth = 0.035;  // the inner lips apart, of the eyes' distance
constexpr double kRing = 0.22;        // the fixed ring outside the jaw line, eye distances

double luma(const portrait::Rgb& c) {
    return 0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2];
}

// Of the pixels between the inner lips, how many are tooth-white: bright as the eyes' whites,
// uncoloured.
std::pair<int, int> toothWhite(const Observed& o, const portrait::PhotoLight& light) {
    const Landmarks& f = *o.points;
    const synth::Contour inner = geometry::innerLipContour(f);
    int inside = 0, white = 0;
    for (int y = 0; y < o.image.height; ++y) {
        for (int x = 0; x < o.image.width; ++x) {
            if (!synth::insideContour(inner, {x + 0.5, y + 0.5})) {
                continue;
            }
            const uint8_t* p = o.image.at(x, y);
            const portrait::Rgb c = {double(p[0]), double(p[1]), double(p[2])};
            ++inside;
            white +=
                luma(c) > 0.75 * luma(light.sclera) &&
                *std::max_element(c.begin(), c.end()) - *std::min_element(c.begin(), c.end()) < 45;
        }
    }
    return {inside, white};
}

// Of the pixels in the eyes' boxes, how many are clipped white: glare on glasses.
std::pair<int, int> glare(const Observed& o) {
    const Landmarks& f = *o.points;
    const double iod = geometry::interOcular(f);
    int eyes = 0, clipped = 0;
    for (const size_t first : {size_t(36), size_t(42)}) {
        double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
        for (size_t i = first; i < first + 6; ++i) {
            x0 = std::min(x0, f[i].x), y0 = std::min(y0, f[i].y), x1 = std::max(x1, f[i].x),
            y1 = std::max(y1, f[i].y);
        }
        const double grow = 0.08 * iod;
        for (int y = std::max(0, int(y0 - grow)); y <= std::min(o.image.height - 1, int(y1 + grow));
             ++y) {
            for (int x = std::max(0, int(x0 - grow));
                 x <= std::min(o.image.width - 1, int(x1 + grow)); ++x) {
                const uint8_t* p = o.image.at(x, y);
                ++eyes;
                clipped += std::min({p[0], p[1], p[2]}) >= 250;
            }
        }
    }
    return {eyes, clipped};
}

// What a portrait must be: the session's checks on a photo (no face, several, EXIF) and, for one
// photo that stands for all, frontal within 15°, the mouth closed and no teeth showing, a face
// large enough, the skin neither black nor blown out, and no glare over the eyes.
void checkPortrait(const Observed& o, const portrait::PhotoLight& light, PhotoReport& r) {
    const double turned = std::max(std::abs(r.pose.yawDegrees), std::abs(r.pose.rollDegrees));
    if (turned >= kFrontalPortraitWarningDegrees) {
        add(r, turned > kFrontalPortraitErrorDegrees ? Severity::Error : Severity::Warning,
            format("the face is not frontal (yaw %.0f°, roll %.0f°; an error beyond %.0f°, a "
                   "warning from %.0f°): one portrait is warped into every viseme, so it must "
                   "face the camera, the head upright",
                   r.pose.yawDegrees, r.pose.rollDegrees, kFrontalPortraitErrorDegrees,
                   kFrontalPortraitWarningDegrees));
    }
    const Landmarks& f = *o.points;
    const double iod = geometry::interOcular(f);
    double open = 0;  // the mean gap between the inner lips
    for (int k = 0; k < 3; ++k) {
        open += (f[dlib68::kInnerLower[k]].y - f[dlib68::kInnerUpper[k]].y) / 3 / iod;
    }
    if (open > kOpenMouth) {
        add(r, Severity::Error,
            format("the mouth is open (the lips %.2f eye distances apart; closed is under "
                   "%.3f): the portrait must be a neutral face, lips together, relaxed",
                   open, kOpenMouth));
    }
    const auto [inside, white] = toothWhite(o, light);
    if (inside >= 4 && white * 5 >= inside) {
        add(r, Severity::Error,
            format("teeth show between the lips (%.0f%% of the opening is tooth-white): the "
                   "portrait must have its lips together",
                   100.0 * white / inside));
    }
    const double full = iod * o.factor;
    if (full < kSmallFace) {
        add(r, Severity::Warning,
            format("the face is small (%.0f px between the outer eye corners, %.0f wanted): the "
                   "kiosk will enlarge it and it will look soft",
                   full, kSmallFace));
    }
    if (const double skin = luma(light.skin); skin < 40 || skin > 235) {
        add(r, Severity::Error,
            std::string(skin < 40 ? "the skin is nearly black" : "the skin is blown out") +
                format(" (brightness %.0f of 255 on the cheeks): light the face evenly and "
                       "expose for the skin",
                       skin));
    } else if (skin < 70 || skin > 215) {
        add(r, Severity::Warning,
            std::string(skin < 70 ? "the skin is very dark" : "the skin is very bright") +
                format(" (brightness %.0f of 255 on the cheeks): the inside of the mouth is "
                       "lit from it",
                       skin));
    }
    const auto [eyes, clipped] = glare(o);
    if (eyes > 0 && clipped * 20 > eyes) {
        add(r, Severity::Warning,
            format("glare over the eyes (%.0f%% of them clipped white): glasses off, or the light "
                   "moved so that it does not reflect",
                   100.0 * clipped / eyes));
    }
}

// The pairs a warp is fitted on, from the made picture's points to the portrait's; a point at
// (nearly) the place of one already given is left out: two centres at one place make the warp
// singular.
struct Anchors {
    std::vector<Point2> from, to;
    void add(Point2 a, Point2 b) {
        for (const Point2 q : from) {
            if (std::hypot(q.x - a.x, q.y - a.y) < 1.5) {
                return;
            }
        }
        from.push_back(a);
        to.push_back(b);
    }
    // the box's corners and the middles of its sides, where they are
    void fixBorder(const Box& b) {
        for (const double t : {0.0, 0.5, 1.0}) {
            for (const Point2 p :
                 {Point2{b.x + t * b.w, double(b.y)}, Point2{b.x + t * b.w, double(b.y + b.h)},
                  Point2{double(b.x), b.y + t * b.h}, Point2{double(b.x + b.w), b.y + t * b.h}}) {
                add(p, p);
            }
        }
    }
};

// Viseme v: the frame warped to its posture, the inside of the mouth drawn.
Registered synthesise(const Frame& frame, const Landmarks& target, const portrait::MouthModel& m,
                      const portrait::PhotoLight& light, uint32_t seed, PhotoReport& r) {
    Registered g;
    const Landmarks& face = frame.face;
    Anchors anchors;
    for (size_t i = 0; i < face.size(); ++i) {
        anchors.add(target[i], face[i]);
    }
    // fixed: the region's border, and the neck a little below the chin
    const Box& b = frame.region;
    anchors.fixBorder(b);
    const Point2 neck = {face[dlib68::kChin].x, face[dlib68::kChin].y + 0.5 * frame.iod};
    anchors.add(neck, neck);
    // and a ring a third of an eye distance outside the jaw line: the jaw moves within it, the
    // neck, collar and cheeks beyond it do not
    const Point2 mouth = {(face[dlib68::kMouthLeft].x + face[dlib68::kMouthRight].x) / 2,
                          (face[dlib68::kMouthLeft].y + face[dlib68::kMouthRight].y) / 2};
    for (size_t i = 2; i <= 14; ++i) {
        const double dx = face[i].x - mouth.x, dy = face[i].y - mouth.y;
        const double d = std::max(1.0, std::hypot(dx, dy));
        const Point2 ring = {face[i].x + dx / d * kRing * frame.iod,
                             face[i].y + dy / d * kRing * frame.iod};
        anchors.add(ring, ring);
    }
    const auto warp = synth::RbfWarp::fit(anchors.from, anchors.to);
    if (!warp) {
        add(r, Severity::Error, "the posture could not be warped (degenerate landmarks)");
        return g;
    }
    ops::resample(frame.image, *warp, b.x, b.y, b.w, b.h, g.region);
    g.region.makeOpaque();
    if (m.aperture > 0 || m.posture.tuck > 0) {  // else the portrait's own lips, as they are
        portrait::drawInside(g.region, b, m, geometry::innerLipContour(target), light, seed);
    }
    g.points = target;
    g.ok = true;
    r.registered = true;
    return g;
}

// The blink: each upper lid brought down to just above the lower one. Column by column across
// each eye, the lid's skin between the crease (half-way to the brow, fixed) and the lid's margin
// is stretched down to the closed line, and the eye between the margins is pressed into the thin
// band left under it; outside the eyes' corners, where the lids meet, nothing moves. (An RBF on
// the lid points overshot: two anchors a pixel apart moving 8 px apart rippled the brows.)
EyesShut closeEyes(const Frame& frame, PhotoReport& r) {
    EyesShut shut;
    const Landmarks& f = frame.face;
    shut.box = eyesRegion(frame);
    const Box& b = shut.box;
    shut.eyes.region = synth::cropOf(frame.image, b.x, b.y, b.w, b.h);
    // each eye: its corners, the upper lid's and the lower lid's points between, the brow above
    struct Eye {
        size_t outer, upper1, upper2, inner, lower2, lower1, brow;
    };
    for (const Eye e : {Eye{36, 37, 38, 39, 40, 41, 19}, Eye{42, 43, 44, 45, 46, 47, 24}}) {
        const double left = std::min(f[e.outer].x, f[e.inner].x);
        const double right = std::max(f[e.outer].x, f[e.inner].x);
        if (!(right - left > 2)) {
            add(r, Severity::Warning,
                "the eyes could not be closed (their corners meet): no blink");
            return shut;
        }
        // a lid's line through its corners and two points, piecewise linear along x
        const auto line = [&](size_t a, size_t p1, size_t p2, size_t c, double x) {
            std::array<Point2, 4> q = {f[a], f[p1], f[p2], f[c]};
            std::sort(q.begin(), q.end(), [](Point2 m, Point2 n) { return m.x < n.x; });
            for (size_t i = 0; i + 1 < q.size(); ++i) {
                if (x <= q[i + 1].x || i + 2 == q.size()) {
                    const double t = q[i + 1].x > q[i].x ? (x - q[i].x) / (q[i + 1].x - q[i].x) : 0;
                    return q[i].y + (q[i + 1].y - q[i].y) * std::clamp(t, 0.0, 1.0);
                }
            }
            return q[0].y;
        };
        const double browY = f[e.brow].y;
        for (int x = std::max(0, int(std::ceil(left)) - b.x);
             x <= std::min(b.w - 1, int(right) - b.x); ++x) {
            const double fx = x + b.x;
            const double upperPoint = line(e.outer, e.upper1, e.upper2, e.inner, fx);
            const double lowerPoint = line(e.outer, e.lower1, e.lower2, e.inner, fx);
            if (!(lowerPoint > upperPoint + 0.5)) {
                continue;
            }
            // dlib's lid points lie inside the margins: the lids taken a little further out, so
            // that no iris is left above the closed line
            const double open = lowerPoint - upperPoint;
            const double upper = upperPoint - 0.25 * open, lower = lowerPoint + 0.1 * open;
            const double crease = (upper + browY) / 2;
            const double closed = lower - 0.1 * (lower - upper);
            for (int y = std::max(0, int(std::floor(crease)) - b.y);
                 y <= std::min(b.h - 1, int(std::ceil(lower)) - b.y); ++y) {
                const double fy = y + b.y;
                double from = fy;
                if (fy >= crease && fy <= closed) {
                    from = crease + (fy - crease) * (upper - crease) / (closed - crease);
                } else if (fy > closed && fy <= lower) {
                    from = upper + (fy - closed) * (lower - upper) / (lower - closed);
                }
                synth::sampleBilinear(frame.image, {fx, from}, shut.eyes.region.at(x, y));
            }
        }
    }
    shut.eyes.ok = true;
    return shut;
}

}  // namespace

BuildResult buildFromPortrait(const std::filesystem::path& file,
                              const std::filesystem::path& posturesFile,
                              const BuildOptions& options, const LandmarkDetector& detector,
                              const synth::PhoneticTables& tables) {
    const auto started = std::chrono::steady_clock::now();
    BuildResult result;
    BuildReport& report = result.report;
    openReport(options, report);
    report.sessionDir = file.string();
    report.fromPortrait = true;
    const std::vector<presenter::Posture> postures = presenter::loadPostures(posturesFile, tables);
    const auto finish = [&]() {
        report.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        return std::move(result);
    };
    Observed portrait = observe(file, "portrait", 0, options, detector, false);
    Frame frame = frameOf(portrait);
    report.faceX = frame.originX, report.faceY = frame.originY, report.faceFactor = portrait.factor;
    portrait::PhotoLight light;
    if (portrait.points) {
        light = portrait::lightOf(frame.image, frame.face);
        checkPortrait(portrait, light, portrait.report);
    }
    portrait.image = {};
    report.photos.push_back(std::move(portrait.report));
    if (report.failed() || frame.iod <= 0) {
        return finish();
    }
    const presenter::Posture& rest = postures[static_cast<size_t>(tables.restViseme())];
    std::vector<Registered> made(tables.visemes().size());
    for (size_t v = 0; v < made.size(); ++v) {
        PhotoReport r;
        r.file = report.photos[0].file;
        r.role = visemeLabel(tables, static_cast<synth::VisemeId>(v)) + " (made)";
        const Landmarks target = portrait::posed(frame.face, postures[v], rest);
        made[v] = synthesise(frame, target, portrait::mouthModel(frame.face, postures[v], rest),
                             light, static_cast<uint32_t>(v + 1), r);
        report.photos.push_back(std::move(r));
    }
    PhotoReport eyes;
    eyes.file = report.photos[0].file;
    eyes.role = "eyes closed (made)";
    EyesShut shut = closeEyes(frame, eyes);
    report.photos.push_back(std::move(eyes));
    if (report.failed()) {
        return finish();
    }
    const double iod = frame.iod;
    assembleBase(frame, made, shut, options, tables, result);
    if (report.failed()) {
        return finish();
    }
    if (allPointsGiven(options,
                       file.filename().string())) {  // the model was kept away from this face: not
                                                     // run on what was made either
        report.general.push_back({Severity::Note,
                                  "the made visemes are not looked at by dlib: the portrait's 68 "
                                  "points were all given (--points)"});
    } else {
        reportReview(reviewMadeVisemes(result.base, made, iod, detector), tables, report);
    }
    return finish();
}

}  // namespace rosto::photo_builder
