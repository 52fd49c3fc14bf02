#pragma once

// The build's steps on single photos, for base_builder.cpp: observing a photo (landmarks, pose,
// size), registering it onto the base face, matching its light, and the check that each photo
// shows its viseme. Each step adds what it finds to the photo's report.

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "rosto/photo_builder/base_builder.hpp"
#include "rosto/photo_builder/registration.hpp"
#include "rosto/synth/image.hpp"

namespace rosto::photo_builder {

// Sized to the text: "%.1f"-style patterns with up to three numbers.
std::string format(const char* pattern, double a, double b = 0, double c = 0, double d = 0);
void add(PhotoReport& r, Severity s, std::string text);

struct Box {
    int x = 0, y = 0, w = 0, h = 0;
};

// The box from (x0, y0) to (x1, y1), whole pixels, inside a width x height image.
Box clampedBox(double x0, double y0, double x1, double y1, int width, int height);

struct Observed {
    PhotoReport report;
    std::optional<Landmarks> points;  // in `image` coordinates
    synth::RgbaImage image;           // the upright photo, reduced by `factor`
    int factor = 1;
};

// Reads a photo, finds its landmarks (or takes the hand-marked ones) and reduces it so that its
// eyes are `targetIod` apart (or, for the base face, at most options.maxInterOcular). A face
// turned or tilted beyond 10° is a warning, unless `warnIfTurned` is false (a portrait grades its
// pose itself).
Observed observe(const std::filesystem::path& file, const std::string& role, double targetIod,
                 const BuildOptions& options, const LandmarkDetector& detector,
                 bool warnIfTurned = true);

// A viseme photo once registered: its mouth region in base-face pixels and its landmarks there.
struct Registered {
    synth::RgbaImage region;  // the working region of the base face
    Landmarks points{};
    bool ok = false;
};

// Registers an observed photo onto the base face and resamples `region` of it into `out`,
// with the photo's landmarks moved onto the base face; false (and an Error) when it cannot be.
bool registerPhoto(Observed& o, const Landmarks& baseFace, const Box& region,
                   const char* regionName, Registered& out);

// The report's opening, the same for a session and a portrait: who consented (core::InputError
// without it), the presenter's name and source, what the landmark model may be used for.
void openReport(const BuildOptions& options, BuildReport& report);

// The base face, reduced and cut to the head: the frame every photo is registered into.
struct Frame {
    Landmarks face{};
    synth::RgbaImage image;
    Box region;  // where the mouth can be, on the base face: what each viseme photo gives
    double iod = 0;
    int originX = 0, originY = 0;  // where the frame lies in the reduced base photo
};

// The frame of an observed base face (empty without its points); a warning on its report when
// the eyes look closed.
Frame frameOf(Observed& base);

// The eyes shut, for blinking: the region around eyes and brows in `box` of the frame.
struct EyesShut {
    Registered eyes;
    Box box;
    size_t reportRow = 0;  // the photo's row of the report, where laying the blink on reports
};

// The sitter's smile, from a photo of the same sitting smiling with the lips closed: its
// landmarks registered onto the base face (geometry::smileOf), its row added to `report`. None,
// and a warning, when the corners did not rise; nothing at all when `photo` is empty.
std::optional<synth::SmileShape> measureSmile(const std::filesystem::path& photo,
                                              const BuildOptions& options,
                                              const LandmarkDetector& detector, const Frame& frame,
                                              BuildReport& report);

// That region: the brows' and eyes' points, with a quarter of an eye distance each side and below
// and a fifth above.
Box eyesRegion(const Frame& frame);

// Whether all 68 points of this photo were given (--points): the model is then not run on it.
bool allPointsGiven(const BuildOptions& options, const std::string& file);

// The eyes shut, for blinking: the eye region of `photo` (the same person, the same session)
// registered onto the base face; nothing when `photo` is empty, an Error when it cannot be
// registered, a warning when its eyes look open. Its report row is added to `report`.
EyesShut registerEyesClosed(const std::filesystem::path& photo, const BuildOptions& options,
                            const LandmarkDetector& detector, const Frame& frame,
                            BuildReport& report);

// The image base from the frame, a mouth per viseme (registered photos or synthesised ones, in
// the tables' order; report.photos[v + 1] is viseme v's) and the eyes shut: one crop and mask
// for all, the key images with their anchors and light matched, the blink, the blur check, and
// the base's validation. result.base stays empty when the report has an error.
void assembleBase(Frame& frame, const std::vector<Registered>& registered, EyesShut& shut,
                  const BuildOptions& options, const synth::PhoneticTables& tables,
                  BuildResult& result);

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

// Mislabelled or missed shots: a warning on each photo whose mouth does not have its viseme's
// shape, compared with the other photos.
void checkShapes(const std::vector<Registered>& registered, const synth::ImageBase& expected,
                 const synth::PhoneticTables& tables, std::vector<PhotoReport>& photos);

}  // namespace rosto::photo_builder
