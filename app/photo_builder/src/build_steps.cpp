// The build's steps on single photos: observing, registering, and the check of the mouth
// shapes (what build_steps.hpp declares).

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "build_steps.hpp"
#include "face_geometry.hpp"
#include "photo_ops.hpp"
#include "rosto/core/error.hpp"
#include "rosto/core/text.hpp"
#include "rosto/photo_builder/registration.hpp"
#include "rosto/synth/resample.hpp"
#include "rosto/ui/photo.hpp"

namespace rosto::photo_builder {

namespace {

using synth::Point2;

constexpr int kThumbnailHeight = 160;
// A photo's mouth shape distances to the others correlate with its viseme's in the reference at
// about 0.7-0.95 when it shows that viseme; under this it does not.
constexpr double kShapeFit = 0.7;
constexpr double kBetterFit = 0.2;  // and another viseme's follows this much better

// "1-17, 49, 61-68"
std::string pointList(const std::vector<int>& points) {
    std::string out;
    for (size_t i = 0; i < points.size();) {
        size_t j = i;
        while (j + 1 < points.size() && points[j + 1] == points[j] + 1) {
            ++j;
        }
        out += (out.empty() ? "" : ", ") + std::to_string(points[i]) +
               (j > i ? "-" + std::to_string(points[j]) : "");
        i = j + 1;
    }
    return out;
}

// The shape the mislabelling check compares: lip opening, mouth width and chin drop, from
// P1-P5, in units of the rest pose's mouth width.
std::array<double, 3> shapeOf(const std::vector<Point2>& a, double restWidth) {
    return {(a[1].y - a[0].y) / restWidth, (a[3].x - a[2].x) / restWidth,
            (a[4].y - a[0].y) / restWidth};
}

double shapeDistance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
    const double n = static_cast<double>(a.size());
    double ma = 0, mb = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        ma += a[i] / n, mb += b[i] / n;
    }
    double ab = 0, aa = 0, bb = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        ab += (a[i] - ma) * (b[i] - mb), aa += (a[i] - ma) * (a[i] - ma),
            bb += (b[i] - mb) * (b[i] - mb);
    }
    return aa > 0 && bb > 0 ? ab / std::sqrt(aa * bb) : 0;
}

// Hand-marked points (--points) in place of, or in addition to, the detected ones; an Error
// when neither gives all 68.
void takeHandPoints(const BuildOptions& options, Observed& o) {
    PhotoReport& r = o.report;
    const auto hand = options.handPoints.find(r.file);
    if (hand != options.handPoints.end()) {
        std::vector<int> missing;
        int given = 0;
        for (size_t i = 0; i < hand->second.size(); ++i) {
            given += hand->second[i].has_value();
            if (!hand->second[i]) {
                missing.push_back(static_cast<int>(i) + 1);
            }
        }
        if (!o.points && !missing.empty()) {
            add(r, Severity::Error,
                "no face found, and the hand-marked points lack point" +
                    std::string(missing.size() == 1 ? " " : "s ") + pointList(missing) +
                    " (without a face all 68 are needed)");
        } else {
            Landmarks points = o.points.value_or(Landmarks{});
            for (size_t i = 0; i < points.size(); ++i) {
                if (hand->second[i]) {
                    points[i] = *hand->second[i];
                }
            }
            o.points = points;
            r.handPoints = true;
            add(r, Severity::Note,
                std::to_string(given) + " of the 68 points marked by hand (--points)");
        }
    } else if (!o.points) {
        add(r, Severity::Error,
            "no face found: the face must be frontal, lit and in focus; or mark its 68 points by "
            "hand (--points, in the format rosto landmarks prints)");
    }
}

}  // namespace

// A fixed buffer cut the longer findings short.
std::string format(const char* pattern, double a, double b, double c, double d) {
    const int size = std::snprintf(nullptr, 0, pattern, a, b, c, d);
    if (size <= 0) {
        return pattern;
    }
    std::string text(static_cast<size_t>(size) + 1, '\0');
    std::snprintf(text.data(), text.size(), pattern, a, b, c, d);
    text.resize(static_cast<size_t>(size));
    return text;
}

void openReport(const BuildOptions& options, BuildReport& report) {
    if (core::text::trim(options.consent).empty()) {
        throw core::InputError(
            "--consent: required. A real person's face is personal data (biometric data is "
            "sensitive under the LGPD): say who agreed, when and for what use, e.g. --consent "
            "\"Maria Silva, 2026-12-01, atendente virtual dos terminais do Banco X\"");
    }
    report.presenter = options.name;
    report.consent = std::string(core::text::trim(options.consent));
    report.source = options.source;
    if (options.landmarkModel == kDefaultModel) {
        report.general.push_back(
            {Severity::Note,
             "landmarks by dlib's 68-point model (libdlib-data), trained on the iBUG 300-W faces, "
             "whose terms exclude commercial use: for a presenter a business uses, mark all 68 "
             "points of every photo by hand or with a model you are licensed for (--points: the "
             "model is then not run on that photo), or load such a model (--model); "
             "docs/photo-session.md"});
    }
}

Frame frameOf(Observed& base) {
    Frame f;
    if (!base.points) {
        return f;
    }
    const Landmarks& b = *base.points;
    f.iod = geometry::interOcular(b);
    const double iod = f.iod;
    const double cx = (b[36].x + b[45].x) / 2;
    const double eyeY = (b[36].y + b[45].y) / 2;
    const Box head = clampedBox(cx - 2.2 * iod, eyeY - 2.0 * iod, cx + 2.2 * iod, eyeY + 3.8 * iod,
                                base.image.width, base.image.height);
    f.image = synth::cropOf(base.image, head.x, head.y, head.w, head.h);
    f.originX = head.x;
    f.originY = head.y;
    for (size_t i = 0; i < b.size(); ++i) {
        f.face[i] = {b[i].x - head.x, b[i].y - head.y};
    }
    double left = f.face[2].x, right = f.face[14].x, chin = f.face[8].y;
    for (size_t i = 2; i <= 14; ++i) {
        left = std::min(left, f.face[i].x);
        right = std::max(right, f.face[i].x);
        chin = std::max(chin, f.face[i].y);
    }
    f.region = clampedBox(left - 0.3 * iod, f.face[30].y, right + 0.3 * iod, chin + 1.0 * iod,
                          f.image.width, f.image.height);
    const double eyes = geometry::eyeOpening(f.face);
    if (eyes < 0.2) {
        add(base.report, Severity::Warning,
            format("the eyes look closed or half-closed (eye opening %.2f; open eyes are "
                   "about 0.25-0.35): the presenter would look asleep",
                   eyes));
    }
    return f;
}

bool allPointsGiven(const BuildOptions& options, const std::string& file) {
    const auto hand = options.handPoints.find(file);
    return hand != options.handPoints.end() &&
           std::all_of(hand->second.begin(), hand->second.end(),
                       [](const auto& p) { return p.has_value(); });
}

Box eyesRegion(const Frame& frame) {
    const Landmarks& f = frame.face;
    double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
    for (size_t i = 17; i <= 47; ++i) {
        if (i < 27 || i >= 36) {  // brows and eyes
            x0 = std::min(x0, f[i].x), y0 = std::min(y0, f[i].y);
            x1 = std::max(x1, f[i].x), y1 = std::max(y1, f[i].y);
        }
    }
    const double iod = frame.iod;
    return clampedBox(x0 - 0.25 * iod, y0 - 0.2 * iod, x1 + 0.25 * iod, y1 + 0.25 * iod,
                      frame.image.width, frame.image.height);
}

EyesShut registerEyesClosed(const std::filesystem::path& photo, const BuildOptions& options,
                            const LandmarkDetector& detector, const Frame& frame,
                            BuildReport& report) {
    EyesShut shut;
    if (photo.empty()) {
        return shut;
    }
    const double iod = frame.iod;
    Observed o = observe(photo, "eyes closed", iod, options, detector);
    if (o.points && iod > 0) {
        if (const double open = geometry::eyeOpening(*o.points); open >= 0.2) {
            add(o.report, Severity::Warning,
                format("the eyes look open (eye opening %.2f; shut eyes are under 0.15): the "
                       "presenter would blink with its eyes open",
                       open));
        }
        shut.box = eyesRegion(frame);
        shut.eyes.ok = registerPhoto(o, frame.face, shut.box, "eye region", shut.eyes);
    }
    shut.reportRow = report.photos.size();
    report.photos.push_back(std::move(o.report));
    return shut;
}

std::optional<synth::SmileShape> measureSmile(const std::filesystem::path& photo,
                                              const BuildOptions& options,
                                              const LandmarkDetector& detector, const Frame& frame,
                                              BuildReport& report) {
    std::optional<synth::SmileShape> shape;
    if (photo.empty()) {
        return shape;
    }
    Observed o = observe(photo, "smile", frame.iod, options, detector);
    Registered smiling;
    if (o.points && frame.iod > 0 &&
        registerPhoto(o, frame.face, frame.region, "mouth region", smiling)) {
        shape = geometry::smileOf(frame.face, smiling.points);
        if (shape) {
            add(o.report, Severity::Note,
                format("the smile: the mouth's corners %.3f out and %.3f up, the lower lids %.3f "
                       "up (eye distances)",
                       shape->out, shape->up, shape->lids));
        } else {
            add(o.report, Severity::Warning,
                "the mouth's corners are no higher than in the base face: not a smile; the "
                "presenter smiles as an average face does");
        }
    }
    report.photos.push_back(std::move(o.report));
    return shape;
}

void add(PhotoReport& r, Severity s, std::string text) {
    r.findings.push_back({s, std::move(text)});
}

Box clampedBox(double x0, double y0, double x1, double y1, int width, int height) {
    Box b;
    b.x = std::clamp(static_cast<int>(std::floor(x0)), 0, width - 1);
    b.y = std::clamp(static_cast<int>(std::floor(y0)), 0, height - 1);
    b.w = std::clamp(static_cast<int>(std::ceil(x1)), b.x + 1, width) - b.x;
    b.h = std::clamp(static_cast<int>(std::ceil(y1)), b.y + 1, height) - b.y;
    return b;
}

Observed observe(const std::filesystem::path& file, const std::string& role, double targetIod,
                 const BuildOptions& options, const LandmarkDetector& detector, bool warnIfTurned) {
    Observed o;
    PhotoReport& r = o.report;
    r.file = file.filename().string();
    r.role = role;
    ui::Photo photo;
    try {
        photo = ui::loadPhoto(file);
    } catch (const core::InputError& e) {
        add(r, Severity::Error, e.detail());
        return o;
    }
    r.width = photo.image.width;
    r.height = photo.image.height;
    r.exifOrientation = photo.exifOrientation;
    if (photo.exifOrientation != 1) {
        add(r, Severity::Note,
            "EXIF orientation " + std::to_string(photo.exifOrientation) + ": turned upright");
    }
    r.thumbnail = ops::shrink(
        photo.image, std::max(1, (photo.image.height + kThumbnailHeight - 1) / kThumbnailHeight));
    // All 68 marked by hand: the model is not run on this photo at all (its terms may not allow
    // the use: docs/photo-session.md)
    if (!allPointsGiven(options, r.file)) {
        const auto faces = detector.detect(photo.image);
        r.faces = static_cast<int>(faces.size());
        if (!faces.empty()) {
            o.points = faces[0].points;
        }
        if (faces.size() > 1) {
            add(r, Severity::Warning,
                std::to_string(faces.size()) +
                    " faces; the largest is used (one person per photo)");
        }
    }
    takeHandPoints(options, o);
    if (!o.points) {
        return o;
    }
    FaceLandmarks located;
    located.points = *o.points;
    r.pose = estimatePose(located);
    if (warnIfTurned && !r.pose.frontal()) {
        add(r, Severity::Warning,
            format("the face is not frontal (yaw %.0f°, roll %.0f°; at most %.0f° each): the "
                   "camera straight in front, the head upright",
                   r.pose.yawDegrees, r.pose.rollDegrees, kFrontalSessionDegrees));
    }
    const double iod = geometry::interOcular(*o.points);
    if (!(iod >= 8)) {
        add(r, Severity::Error,
            format("the eyes are %.1f px apart: the face is far too small", iod));
        o.points.reset();
        return o;
    }
    o.factor = targetIod > 0
                   ? std::max(1, static_cast<int>(std::lround(iod / targetIod)))
                   : std::max(1, static_cast<int>(std::ceil(iod / options.maxInterOcular)));
    o.image = ops::shrink(photo.image, o.factor);
    for (auto& p : *o.points) {
        p = ops::shrunkPoint(p, o.factor);
    }
    return o;
}

bool registerPhoto(Observed& o, const Landmarks& baseFace, const Box& region,
                   const char* regionName, Registered& out) {
    PhotoReport& r = o.report;
    if (!o.points) {
        return false;
    }
    const double iod = geometry::interOcular(baseFace);
    const auto reg = registerOnto(baseFace, *o.points);
    if (!reg) {
        add(r, Severity::Error,
            "the eye and nose points are degenerate (on one line): cannot register");
        return false;
    }
    r.registered = true;
    r.residualMeanPx = reg->residualMeanPx;
    r.residualMaxPx = reg->residualMaxPx;
    if (reg->residualMaxPx > 0.05 * iod) {
        add(r, Severity::Warning,
            format("the eye and nose points disagree with the base face's by up to %.1f px after "
                   "registration: the head moved or turned between shots, or a point is misplaced "
                   "(check with rosto landmarks)",
                   reg->residualMaxPx));
    }
    const long outside =
        ops::resample(o.image, reg->toPhoto, region.x, region.y, region.w, region.h, out.region);
    if (outside > static_cast<long>(region.w) * region.h / 100) {
        add(r, Severity::Warning,
            std::string(format("%.0f%% of the ",
                               100.0 * static_cast<double>(outside) / (region.w * region.h))) +
                regionName + " lies outside the photo: frame all photos alike");
    }
    for (size_t i = 0; i < out.points.size(); ++i) {
        out.points[i] = reg->toBase((*o.points)[i]);
    }
    return true;
}

// Mislabelled or missed shots. A person's mouth shapes are not the reference's (the built-in
// presenter), but how far each viseme is from every other is alike: a photo whose distances to
// the other photos do not follow its viseme's distances to the other visemes is not that
// viseme. It is named with the viseme whose distances it does follow best.
void checkShapes(const std::vector<Registered>& registered, const synth::ImageBase& expected,
                 const synth::PhoneticTables& tables, std::vector<PhotoReport>& photos) {
    const auto rest = static_cast<size_t>(tables.restViseme());
    const size_t n = registered.size();
    if (expected.mouths.size() != n || !registered[rest].ok) {
        return;
    }
    std::vector<size_t> ok;
    std::vector<std::array<double, 3>> seen(n), meant(n);
    const auto width = [](const std::vector<Point2>& a) { return a[3].x - a[2].x; };
    const double builtRest = width(geometry::mouthAnchors(registered[rest].points));
    const double expectedRest = width(expected.mouths[rest].anchors);
    if (!(builtRest > 0) || !(expectedRest > 0)) {
        return;
    }
    for (size_t v = 0; v < n; ++v) {
        meant[v] = shapeOf(expected.mouths[v].anchors, expectedRest);
        if (registered[v].ok) {
            ok.push_back(v);
            seen[v] = shapeOf(geometry::mouthAnchors(registered[v].points), builtRest);
        }
    }
    if (ok.size() < 8) {
        return;  // too few photos to tell
    }
    // How well photo v's distances to the other photos follow viseme w's distances to them;
    // photos already suspected are left out of "the other photos".
    std::vector<bool> suspect(n, false);
    const auto fit = [&](size_t v, size_t w) {
        std::vector<double> observed, reference;
        for (const size_t u : ok) {
            if (u != v && u != w && !suspect[u]) {
                observed.push_back(shapeDistance(seen[v], seen[u]));
                reference.push_back(shapeDistance(meant[w], meant[u]));
            }
        }
        return correlation(observed, reference);
    };
    // The worst misfit first, then again without it: one swapped pair disturbs every photo's
    // distances to those two, and would otherwise cast doubt on innocent photos as well.
    for (size_t round = 0; round < ok.size() / 4; ++round) {
        size_t worst = n, worstBest = n;
        double worstOwn = 0, worstGain = 0, worstBestFit = 0;
        for (const size_t v : ok) {
            if (suspect[v]) {
                continue;
            }
            const double own = fit(v, v);
            if (own >= kShapeFit) {
                continue;
            }
            size_t best = v;
            double bestFit = own;
            for (size_t w = 0; w < n; ++w) {
                if (const double f = fit(v, w); f > bestFit) {
                    best = w, bestFit = f;
                }
            }
            if (bestFit - own > worstGain) {
                worst = v, worstBest = best, worstOwn = own, worstGain = bestFit - own,
                worstBestFit = bestFit;
            }
        }
        if (worst == n || worstGain < kBetterFit) {
            break;
        }
        suspect[worst] = true;
        add(photos[worst + 1], Severity::Warning,
            "the mouth does not have the shape of <" + tables.visemes()[worst].name +
                ">: compared with the other photos it fits <" + tables.visemes()[worst].name +
                format("> at only %.2f", worstOwn) + " and <" + tables.visemes()[worstBest].name +
                format("> at %.2f (1 is a perfect fit): mislabelled, or a missed shot?",
                       worstBestFit));
    }
}

}  // namespace rosto::photo_builder
