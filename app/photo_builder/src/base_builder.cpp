// The build: observe every photo (landmarks, pose), register the viseme photos onto the base
// face, then cut, match and check the mouths together (the crop and the mask must cover all).

#include "rosto/photo_builder/base_builder.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <set>
#include <stdexcept>
#include <thread>

#include "face_geometry.hpp"
#include "photo_ops.hpp"
#include "rosto/core/error.hpp"
#include "rosto/core/text.hpp"
#include "rosto/photo_builder/registration.hpp"
#include "rosto/synth/mask.hpp"
#include "rosto/synth/resample.hpp"
#include "rosto/ui/photo.hpp"

namespace rosto::photo_builder {

bool BuildReport::failed() const {
    return count(Severity::Error) > 0;
}

int BuildReport::count(Severity severity) const {
    int n = 0;
    for (const auto& f : general) {
        n += f.severity == severity;
    }
    for (const auto& p : photos) {
        for (const auto& f : p.findings) {
            n += f.severity == severity;
        }
    }
    return n;
}

namespace {

using synth::Point2;

constexpr int kThumbnailHeight = 160;
// The mask: fully visible up to this far (in eye distances) around lips and lower jaw of every
// photo, fading out over the next band.
constexpr double kInnerMargin = 0.08;
constexpr double kFadeBand = 0.25;
// A photo's mouth shape distances to the others correlate with its viseme's in the reference at
// about 0.7-0.95 when it shows that viseme; under this it does not.
constexpr double kShapeFit = 0.7;
constexpr double kBetterFit = 0.2;  // and another viseme's follows this much better

// Sized to the text: a fixed buffer cut the longer findings short.
std::string format(const char* pattern, double a, double b = 0, double c = 0) {
    const int size = std::snprintf(nullptr, 0, pattern, a, b, c);
    if (size <= 0) {
        return pattern;
    }
    std::string text(static_cast<size_t>(size) + 1, '\0');
    std::snprintf(text.data(), text.size(), pattern, a, b, c);
    text.resize(static_cast<size_t>(size));
    return text;
}

void add(PhotoReport& r, Severity s, std::string text) {
    r.findings.push_back({s, std::move(text)});
}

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

struct Observed {
    PhotoReport report;
    std::optional<Landmarks> points;  // in `image` coordinates
    synth::RgbaImage image;           // the upright photo, reduced by `factor`
    int factor = 1;
};

// Reads a photo, finds its landmarks (or takes the hand-marked ones) and reduces it so that its
// eyes are `targetIod` apart (or, for the base face, at most options.maxInterOcular).
Observed observe(const std::filesystem::path& file, const std::string& role, double targetIod,
                 const BuildOptions& options, const LandmarkDetector& detector) {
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
    const auto faces = detector.detect(photo.image);
    r.faces = static_cast<int>(faces.size());
    if (!faces.empty()) {
        o.points = faces[0].points;
    }
    if (faces.size() > 1) {
        add(r, Severity::Warning,
            std::to_string(faces.size()) + " faces; the largest is used (one person per photo)");
    }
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
    if (!o.points) {
        return o;
    }
    FaceLandmarks located;
    located.points = *o.points;
    r.pose = estimatePose(located);
    if (!r.pose.frontal()) {
        add(r, Severity::Warning,
            format("the face is not frontal (yaw %.0f°, roll %.0f°; at most 10° each): the "
                   "camera straight in front, the head upright",
                   r.pose.yawDegrees, r.pose.rollDegrees));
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

struct Box {
    int x = 0, y = 0, w = 0, h = 0;
};

Box clampedBox(double x0, double y0, double x1, double y1, int width, int height) {
    Box b;
    b.x = std::clamp(static_cast<int>(std::floor(x0)), 0, width - 1);
    b.y = std::clamp(static_cast<int>(std::floor(y0)), 0, height - 1);
    b.w = std::clamp(static_cast<int>(std::ceil(x1)), b.x + 1, width) - b.x;
    b.h = std::clamp(static_cast<int>(std::ceil(y1)), b.y + 1, height) - b.y;
    return b;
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

// A viseme photo once registered: its mouth region in base-face pixels and its landmarks there.
struct Registered {
    synth::RgbaImage region;  // the working region of the base face
    Landmarks points{};
    bool ok = false;
};

// Registers an observed photo onto the base face and resamples `region` of it into `out`,
// with the photo's landmarks moved onto the base face; false (and an Error) when it cannot be.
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

// One gain per channel bringing `image`'s mean over the band to `reference`'s there (both the
// same size), applied to all of `image`; a warning when the light or the colour was far off.
template <typename InBand>
void matchLight(const synth::RgbaImage& reference, InBand inBand, synth::RgbaImage& image,
                PhotoReport& r) {
    std::array<double, 3> want{0, 0, 0}, have{0, 0, 0};
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            if (inBand(x, y)) {
                for (size_t c = 0; c < 3; ++c) {
                    want[c] += reference.at(x, y)[c];
                    have[c] += image.at(x, y)[c];
                }
            }
        }
    }
    for (size_t c = 0; c < 3; ++c) {
        r.gain[c] = have[c] > 0 ? std::clamp(want[c] / have[c], 0.5, 2.0) : 1.0;
    }
    for (size_t i = 0; i < image.pixels.size(); i += 4) {
        for (size_t c = 0; c < 3; ++c) {
            image.pixels[i + c] = static_cast<uint8_t>(
                std::clamp(std::lround(image.pixels[i + c] * r.gain[c]), 0L, 255L));
        }
    }
    const double exposure = (r.gain[0] + r.gain[1] + r.gain[2]) / 3;
    const double balance =
        std::max({r.gain[0], r.gain[1], r.gain[2]}) / std::min({r.gain[0], r.gain[1], r.gain[2]});
    if (exposure < 0.8 || exposure > 1.25) {
        add(r, Severity::Warning,
            format("lit very differently from the base face (brightness corrected ×%.2f): the "
                   "same light for every photo",
                   exposure));
    } else if (balance > 1.12) {
        add(r, Severity::Warning,
            format("colour differs from the base face (white balance corrected: R ×%.2f, G ×%.2f, "
                   "B ×%.2f): a fixed white balance for every photo",
                   r.gain[0], r.gain[1], r.gain[2]));
    }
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

}  // namespace

BuildResult buildBase(const PhotoSession& session, const BuildOptions& options,
                      const LandmarkDetector& detector, const synth::PhoneticTables& tables) {
    if (core::text::trim(options.consent).empty()) {
        throw core::InputError(
            "--consent: required. A real person's face is personal data (biometric data is "
            "sensitive under the LGPD): say who agreed, when and for what use, e.g. --consent "
            "\"Maria Silva, 2026-12-01, atendente virtual dos terminais do Banco X\"");
    }
    if (session.visemes.size() != tables.visemes().size()) {
        throw std::invalid_argument("buildBase: the session was not read against these tables");
    }
    const auto started = std::chrono::steady_clock::now();
    BuildResult result;
    BuildReport& report = result.report;
    report.presenter = options.name;
    report.consent = std::string(core::text::trim(options.consent));
    report.source = options.source;
    report.sessionDir = session.dir.string();
    for (const auto& why : session.notUsed) {
        report.general.push_back({Severity::Note, "not used: " + why});
    }
    std::set<std::string> sessionFiles = {session.base.filename().string(),
                                          session.eyesClosed.filename().string()};
    for (const auto& f : session.visemes) {
        sessionFiles.insert(f.filename().string());
    }
    for (const auto& [file, points] : options.handPoints) {
        if (!sessionFiles.count(file)) {
            report.general.push_back(
                {Severity::Warning, "--points: " + file + " is not a photo of this session"});
        }
    }

    // The base face, reduced and cut to the head: the frame every photo is registered into.
    Observed base = observe(session.base, "base face", 0, options, detector);
    Landmarks baseFace{};
    synth::RgbaImage face;
    Box region;  // where the mouth can be, on the base face: what each viseme photo gives
    double iod = 0;
    if (base.points) {
        const Landmarks& b = *base.points;
        iod = geometry::interOcular(b);
        const double cx = (b[36].x + b[45].x) / 2;
        const double eyeY = (b[36].y + b[45].y) / 2;
        const Box head = clampedBox(cx - 2.2 * iod, eyeY - 2.0 * iod, cx + 2.2 * iod,
                                    eyeY + 3.8 * iod, base.image.width, base.image.height);
        face = synth::cropOf(base.image, head.x, head.y, head.w, head.h);
        for (size_t i = 0; i < b.size(); ++i) {
            baseFace[i] = {b[i].x - head.x, b[i].y - head.y};
        }
        double left = baseFace[2].x, right = baseFace[14].x, chin = baseFace[8].y;
        for (size_t i = 2; i <= 14; ++i) {
            left = std::min(left, baseFace[i].x);
            right = std::max(right, baseFace[i].x);
            chin = std::max(chin, baseFace[i].y);
        }
        region = clampedBox(left - 0.3 * iod, baseFace[30].y, right + 0.3 * iod, chin + 1.0 * iod,
                            face.width, face.height);
        const double eyes = geometry::eyeOpening(baseFace);
        if (eyes < 0.2) {
            add(base.report, Severity::Warning,
                format("the eyes look closed or half-closed (eye opening %.2f; open eyes are "
                       "about 0.25-0.35): the presenter would look asleep",
                       eyes));
        }
    }
    base.image = {};
    report.photos.push_back(std::move(base.report));

    // The viseme photos are independent of each other: several at a time.
    const size_t n = tables.visemes().size();
    std::vector<Registered> registered(n);
    std::vector<PhotoReport> visemeReports(n);
    std::vector<std::exception_ptr> failures(n);
    std::atomic<size_t> next{0};
    const auto work = [&] {
        for (size_t v = next++; v < n; v = next++) {
            try {
                Observed o = observe(session.visemes[v],
                                     visemeLabel(tables, static_cast<synth::VisemeId>(v)), iod,
                                     options, detector);
                registered[v].ok = iod > 0 && registerPhoto(o, baseFace, region,
                                                            "mouth-and-chin region", registered[v]);
                visemeReports[v] = std::move(o.report);
            } catch (...) {
                failures[v] = std::current_exception();
            }
        }
    };
    const unsigned threads = options.threads > 0
                                 ? std::min(options.threads, 4u)
                                 : std::clamp(std::thread::hardware_concurrency(), 1u, 4u);
    std::vector<std::thread> helpers(threads - 1);
    for (auto& t : helpers) {
        t = std::thread(work);
    }
    work();
    for (auto& t : helpers) {
        t.join();
    }
    for (const auto& failure : failures) {
        if (failure) {
            std::rethrow_exception(failure);
        }
    }
    for (auto& r : visemeReports) {
        report.photos.push_back(std::move(r));
    }
    // The eyes shut, for blinking: the region around eyes and brows, from its own photo.
    Registered eyes;
    Box eyesBox;
    if (!session.eyesClosed.empty()) {
        Observed o = observe(session.eyesClosed, "eyes closed", iod, options, detector);
        if (o.points && iod > 0) {
            if (const double open = geometry::eyeOpening(*o.points); open >= 0.2) {
                add(o.report, Severity::Warning,
                    format("the eyes look open (eye opening %.2f; shut eyes are under 0.15): the "
                           "presenter would blink with its eyes open",
                           open));
            }
            double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
            for (size_t i = 17; i <= 47; ++i) {
                if (i < 27 || i >= 36) {  // brows and eyes
                    x0 = std::min(x0, baseFace[i].x), y0 = std::min(y0, baseFace[i].y);
                    x1 = std::max(x1, baseFace[i].x), y1 = std::max(y1, baseFace[i].y);
                }
            }
            eyesBox = clampedBox(x0 - 0.25 * iod, y0 - 0.2 * iod, x1 + 0.25 * iod, y1 + 0.25 * iod,
                                 face.width, face.height);
            eyes.ok = registerPhoto(o, baseFace, eyesBox, "eye region", eyes);
        }
        report.photos.push_back(std::move(o.report));
    }
    if (options.expectedShapes != nullptr) {
        checkShapes(registered, *options.expectedShapes, tables, report.photos);
    }
    const auto finish = [&]() {
        report.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        return std::move(result);
    };
    if (report.failed()) {
        return finish();
    }

    // One crop and one mask for all: around every photo's lips and lower jaw.
    std::vector<Point2> cover = geometry::mouthAndChin(baseFace);
    for (const auto& g : registered) {
        const auto more = geometry::mouthAndChin(g.points);
        cover.insert(cover.end(), more.begin(), more.end());
    }
    const synth::Contour inner = geometry::grownHull(cover, kInnerMargin * iod);
    const synth::Contour outer = geometry::grownHull(inner, kFadeBand * iod);
    double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
    for (const Point2 p : outer) {
        x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x),
        y1 = std::max(y1, p.y);
    }
    const Box crop =
        clampedBox(std::max(x0, double(region.x)), std::max(y0, double(region.y)),
                   std::min(x1 + 1, double(region.x + region.w)),
                   std::min(y1 + 1, double(region.y + region.h)), face.width, face.height);
    const auto toCrop = [&](synth::Contour c) {
        for (auto& p : c) {
            p = {p.x - crop.x, p.y - crop.y};
        }
        return c;
    };

    synth::ImageBase& built = result.base;
    built.presenter = options.name;
    built.source = options.source;
    built.consent = report.consent;
    built.voice = options.voice;
    built.anchorNames = geometry::anchorNames();
    // N1-N3 fixed on the nose's base, in every key image where the base face has it (registration
    // put every photo's nose there), when the crop reaches it: the mask's fading band often does,
    // and without them the two key images' warps carried the nose apart half-way through a
    // transition (7.4 px from <i1> to <u> on the test portrait): two noses, faintly.
    std::vector<Point2> nose;
    for (const Point2 p : geometry::noseAnchors(baseFace)) {
        nose.push_back({p.x - crop.x, p.y - crop.y});
    }
    if (!std::all_of(nose.begin(), nose.end(), [&](Point2 p) {
            return p.x >= 1 && p.y >= 1 && p.x <= crop.w - 2 && p.y <= crop.h - 2;
        })) {
        nose.clear();
    } else {
        const auto names = geometry::noseAnchorNames();
        built.anchorNames.insert(built.anchorNames.end(), names.begin(), names.end());
    }
    built.cropX = crop.x;
    built.cropY = crop.y;
    built.mask = synth::buildMask(crop.w, crop.h, toCrop(inner), toCrop(outer));
    const synth::RgbaImage baseCrop = synth::cropOf(face, crop.x, crop.y, crop.w, crop.h);
    synth::GreyImage full(crop.w, crop.h);
    for (size_t i = 0; i < full.pixels.size(); ++i) {
        full.pixels[i] = built.mask.pixels[i] == 255 ? 255 : 0;
    }
    report.photos[0].sharpness = ops::sharpness(baseCrop, full);

    // Exposure and white balance: each crop matched to the base face over the mask's fading
    // band (what surrounds the mouth: cheeks, neck).
    const auto inBand = [&](int x, int y) {
        const uint8_t a = built.mask.at(x, y);
        return a > 0 && a < 255;
    };
    for (synth::VisemeId v = 0; v < static_cast<synth::VisemeId>(registered.size()); ++v) {
        const Registered& g = registered[static_cast<size_t>(v)];
        PhotoReport& r = report.photos[static_cast<size_t>(v) + 1];
        synth::MouthImage m;
        m.image = synth::cropOf(g.region, crop.x - region.x, crop.y - region.y, crop.w, crop.h);
        // A key image's alpha marks the mouth's opening (docs/image-base.md), so that the
        // renderer dissolves the inside of the mouth faster than the skin; a photo's own
        // transparency must not pass for it.
        m.image.makeOpaque();
        ops::markOpening(m.image, toCrop(geometry::innerLipContour(g.points)));
        matchLight(baseCrop, inBand, m.image, r);
        r.sharpness = ops::sharpness(m.image, full);
        for (const Point2 p : geometry::mouthAnchors(g.points)) {
            m.anchors.push_back({std::clamp(p.x - crop.x, 0.0, crop.w - 1.0),
                                 std::clamp(p.y - crop.y, 0.0, crop.h - 1.0)});
        }
        for (const Point2 p : geometry::borderAnchors(crop.w, crop.h)) {
            m.anchors.push_back(p);
        }
        m.anchors.insert(m.anchors.end(), nose.begin(), nose.end());
        built.mouths.push_back(std::move(m));
    }
    if (eyes.ok) {
        // Feathered over its outer band, so that it lies on the face without an edge, and
        // matched to the face over that band.
        synth::RgbaImage& e = eyes.region;
        const int feather = std::max(2, static_cast<int>(0.12 * iod));
        const auto edge = [&](int x, int y) {
            return std::min({x, y, e.width - 1 - x, e.height - 1 - y});
        };
        matchLight(
            synth::cropOf(face, eyesBox.x, eyesBox.y, eyesBox.w, eyesBox.h),
            [&](int x, int y) { return edge(x, y) < feather; }, e, report.photos.back());
        for (int y = 0; y < e.height; ++y) {
            for (int x = 0; x < e.width; ++x) {
                e.at(x, y)[3] = static_cast<uint8_t>(255 * std::min(edge(x, y), feather) / feather);
            }
        }
        built.eyesClosed = std::move(e);
        built.eyesX = eyesBox.x;
        built.eyesY = eyesBox.y;
    }
    built.face = std::move(face);

    // Blur: against the session's own typical sharpness (a figure's scale depends on the face),
    // over the photos whose mouth is used: the base face and the visemes.
    const auto mouthPhotos = report.photos.begin() + static_cast<long>(registered.size()) + 1;
    std::vector<double> sharp;
    for (auto p = report.photos.begin(); p != mouthPhotos; ++p) {
        sharp.push_back(p->sharpness);
    }
    std::nth_element(sharp.begin(), sharp.begin() + static_cast<long>(sharp.size() / 2),
                     sharp.end());
    const double median = sharp[sharp.size() / 2];
    for (auto p = report.photos.begin(); p != mouthPhotos; ++p) {
        if (p->sharpness < 0.35 * median) {
            add(*p, Severity::Warning,
                format("blurred: the mouth region has %.0f%% of the session's usual sharpness "
                       "(focus on the mouth, a shorter exposure, the head still)",
                       100 * p->sharpness / median));
        }
    }
    for (const auto& problem : synth::validateImageBase(built, tables)) {
        report.general.push_back({Severity::Error, "the base built is not valid: " + problem});
    }
    if (report.failed()) {
        result.base = {};
    }
    return finish();
}

}  // namespace rosto::photo_builder
