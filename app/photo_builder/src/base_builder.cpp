// The build: observe every photo (landmarks, pose), register the viseme photos onto the base
// face, then cut, match and check the mouths together (the crop and the mask must cover all).
// The steps on single photos are in build_steps.cpp.

#include "rosto/photo_builder/base_builder.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <set>
#include <stdexcept>
#include <thread>

#include "build_steps.hpp"
#include "face_geometry.hpp"
#include "movement_check.hpp"
#include "photo_ops.hpp"
#include "rosto/core/error.hpp"
#include "rosto/core/text.hpp"
#include "rosto/synth/mask.hpp"
#include "rosto/synth/resample.hpp"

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

// The mask: fully visible up to this far (in eye distances) around lips and lower jaw of every
// photo, fading out over the next band.
constexpr double kInnerMargin = 0.08;
constexpr double kFadeBand = 0.25;

// The report's opening: who consented, where from, what of the session is not used.
void startReport(const PhotoSession& session, const BuildOptions& options,
                 const synth::PhoneticTables& tables, BuildReport& report) {
    openReport(options, report);
    if (session.visemes.size() != tables.visemes().size()) {
        throw std::invalid_argument("buildBase: the session was not read against these tables");
    }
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
}

// The viseme photos, observed and registered; they are independent of each other: several at
// a time. Their reports join `report` in the tables' order.
std::vector<Registered> registerVisemes(const PhotoSession& session, const BuildOptions& options,
                                        const LandmarkDetector& detector,
                                        const synth::PhoneticTables& tables, const Frame& frame,
                                        BuildReport& report) {
    const size_t n = tables.visemes().size();
    std::vector<Registered> registered(n);
    std::vector<PhotoReport> visemeReports(n);
    std::vector<std::exception_ptr> failures(n);
    std::atomic<size_t> next{0};
    const auto work = [&] {
        for (size_t v = next++; v < n; v = next++) {
            try {
                Observed o = observe(session.visemes[v],
                                     visemeLabel(tables, static_cast<synth::VisemeId>(v)),
                                     frame.iod, options, detector);
                registered[v].ok =
                    frame.iod > 0 && registerPhoto(o, frame.face, frame.region,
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
    return registered;
}

// One crop and one mask for all: around every photo's lips and lower jaw.
struct Cut {
    Box crop;
    synth::Contour inner, outer;  // in crop pixels

    synth::Contour toCrop(synth::Contour c) const {
        for (auto& p : c) {
            p = {p.x - crop.x, p.y - crop.y};
        }
        return c;
    }
};

Cut cutAround(const Frame& frame, const std::vector<Registered>& registered) {
    std::vector<Point2> cover = geometry::mouthAndChin(frame.face);
    for (const auto& g : registered) {
        const auto more = geometry::mouthAndChin(g.points);
        cover.insert(cover.end(), more.begin(), more.end());
    }
    const synth::Contour inner = geometry::grownHull(cover, kInnerMargin * frame.iod);
    const synth::Contour outer = geometry::grownHull(inner, kFadeBand * frame.iod);
    double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
    for (const Point2 p : outer) {
        x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x),
        y1 = std::max(y1, p.y);
    }
    const Box& region = frame.region;
    Cut cut;
    cut.crop = clampedBox(std::max(x0, double(region.x)), std::max(y0, double(region.y)),
                          std::min(x1 + 1, double(region.x + region.w)),
                          std::min(y1 + 1, double(region.y + region.h)), frame.image.width,
                          frame.image.height);
    cut.inner = cut.toCrop(inner);
    cut.outer = cut.toCrop(outer);
    return cut;
}

// N1-N3 fixed on the nose's base, in every key image where the base face has it (registration
// put every photo's nose there), when the crop reaches it: the mask's fading band often does,
// and without them the two key images' warps carried the nose apart half-way through a
// transition: two noses, faintly.
std::vector<Point2> noseAnchors(const Frame& frame, const Cut& cut, synth::ImageBase& built) {
    std::vector<Point2> nose;
    const Box& crop = cut.crop;
    for (const Point2 p : geometry::noseAnchors(frame.face)) {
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
    return nose;
}

// The key images: each registered photo's crop, its opening marked, its exposure and white
// balance matched to the base face over the mask's fading band (what surrounds the mouth:
// cheeks, neck), its anchors.
void addMouths(const Frame& frame, const std::vector<Registered>& registered, const Cut& cut,
               const std::vector<Point2>& nose, synth::ImageBase& built, BuildReport& report) {
    const Box& crop = cut.crop;
    const Box& region = frame.region;
    const synth::RgbaImage baseCrop = synth::cropOf(frame.image, crop.x, crop.y, crop.w, crop.h);
    synth::GreyImage full(crop.w, crop.h);
    for (size_t i = 0; i < full.pixels.size(); ++i) {
        full.pixels[i] = built.mask.pixels[i] == 255 ? 255 : 0;
    }
    report.photos[0].sharpness = ops::sharpness(baseCrop, full);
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
        ops::markOpening(m.image, cut.toCrop(geometry::innerLipContour(g.points)));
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
}

// Feathered over its outer band, so that it lies on the face without an edge, and matched to
// the face over that band.
void addEyesClosed(const Frame& frame, EyesShut& shut, synth::ImageBase& built,
                   PhotoReport& report) {
    synth::RgbaImage& e = shut.eyes.region;
    const Box& box = shut.box;
    const int feather = std::max(2, static_cast<int>(0.12 * frame.iod));
    const auto edge = [&](int x, int y) {
        return std::min({x, y, e.width - 1 - x, e.height - 1 - y});
    };
    matchLight(
        synth::cropOf(frame.image, box.x, box.y, box.w, box.h),
        [&](int x, int y) { return edge(x, y) < feather; }, e, report);
    for (int y = 0; y < e.height; ++y) {
        for (int x = 0; x < e.width; ++x) {
            e.at(x, y)[3] = static_cast<uint8_t>(255 * std::min(edge(x, y), feather) / feather);
        }
    }
    built.eyesClosed = std::move(e);
    built.eyesX = box.x;
    built.eyesY = box.y;
}

// Blur: against the session's own typical sharpness (a figure's scale depends on the face),
// over the photos whose mouth is used: the base face and the visemes.
void checkBlur(size_t visemes, BuildReport& report) {
    const auto mouthPhotos = report.photos.begin() + static_cast<long>(visemes) + 1;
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
}

}  // namespace

void assembleBase(Frame& frame, const std::vector<Registered>& registered, EyesShut& shut,
                  const BuildOptions& options, const synth::PhoneticTables& tables,
                  BuildResult& result) {
    BuildReport& report = result.report;
    synth::ImageBase& built = result.base;
    built.presenter = options.name;
    built.source = options.source;
    built.consent = report.consent;
    built.voice = options.voice;
    built.anchorNames = geometry::anchorNames();
    const Cut cut = cutAround(frame, registered);
    const std::vector<Point2> nose = noseAnchors(frame, cut, built);
    built.cropX = cut.crop.x;
    built.cropY = cut.crop.y;
    built.mask = synth::buildMask(cut.crop.w, cut.crop.h, cut.inner, cut.outer);
    addMouths(frame, registered, cut, nose, built, report);
    if (shut.eyes.ok) {
        addEyesClosed(frame, shut, built, report.photos[shut.reportRow]);
    }
    built.face = std::move(frame.image);
    checkBlur(registered.size(), report);
    for (const auto& problem : synth::validateImageBase(built, tables)) {
        report.general.push_back({Severity::Error, "the base built is not valid: " + problem});
    }
    if (report.failed()) {
        result.base = {};
    }
}

BuildResult buildBase(const PhotoSession& session, const BuildOptions& options,
                      const LandmarkDetector& detector, const synth::PhoneticTables& tables) {
    const auto started = std::chrono::steady_clock::now();
    BuildResult result;
    BuildReport& report = result.report;
    startReport(session, options, tables, report);
    const auto finish = [&]() {
        report.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        return std::move(result);
    };

    Observed base = observe(session.base, "base face", 0, options, detector);
    Frame frame = frameOf(base);
    report.faceX = frame.originX, report.faceY = frame.originY, report.faceFactor = base.factor;
    base.image = {};
    report.photos.push_back(std::move(base.report));
    const std::vector<Registered> registered =
        registerVisemes(session, options, detector, tables, frame, report);
    EyesShut shut = registerEyesClosed(session.eyesClosed, options, detector, frame, report);
    const std::optional<synth::SmileShape> smile =
        measureSmile(session.smile, options, detector, frame, report);
    if (frame.iod > 0) {
        const Box& r = frame.region;
        checkMovement({frame.face, synth::cropOf(frame.image, r.x, r.y, r.w, r.h), r, frame.iod},
                      registered, tables, report);
    }
    if (options.expectedShapes != nullptr) {
        checkShapes(registered, *options.expectedShapes, tables, report.photos);
    }
    if (report.failed()) {
        return finish();
    }

    assembleBase(frame, registered, shut, options, tables, result);
    if (!report.failed()) {
        result.base.smile = smile;
    }
    return finish();
}

}  // namespace rosto::photo_builder
