#pragma once

// From a photo session to an image base (docs/photo-session.md): landmarks on every photo, each
// viseme photo registered onto the base face with a smoothed RBF warp on points that do not move
// in speech, one mouth-and-chin crop for all, anchors and mask from the landmarks, exposure and
// white balance matched to the base face, and the checks a photographer needs, in a report.

#include <filesystem>
#include <string>
#include <vector>

#include "rosto/photo_builder/landmarks.hpp"
#include "rosto/photo_builder/session.hpp"
#include "rosto/synth/image_base.hpp"
#include "rosto/synth/phonetic_tables.hpp"

namespace rosto::photo_builder {

struct BuildOptions {
    std::string name;             // the presenter's name
    std::string consent;          // who agreed, when, for what use: required
    std::string source;           // provenance, written to the base
    synth::PresenterVoice voice;  // the voice that suits the face (empty: the settings')
    HandPoints handPoints;
    // The shape predictor the detector was loaded from: the report says what libdlib-data's may
    // be used for.
    std::filesystem::path landmarkModel = kDefaultModel;
    // Mouth shapes to expect (the built-in presenter): a viseme photo that looks like another
    // one where these differ clearly is reported as mislabelled or missed. Null: no such check.
    const synth::ImageBase* expectedShapes = nullptr;
    // The base face is reduced (by a whole factor) until its eyes are at most this far apart.
    double maxInterOcular = 200;
    // Viseme photos read at once; 0: one per core, at most four (each holds a decoded photo).
    unsigned threads = 0;
};

enum class Severity { Note, Warning, Error };

struct Finding {
    Severity severity = Severity::Note;
    std::string text;
};

struct PhotoReport {
    std::string file;  // name in the session folder
    std::string role;  // "base face" or "01 <#>"
    int width = 0, height = 0;
    int exifOrientation = 1;
    int faces = 0;
    bool handPoints = false;
    FacePose pose;
    bool registered = false;
    double residualMeanPx = 0, residualMaxPx = 0;  // at the reference points, base-face pixels
    double gain[3] = {1, 1, 1};                    // photometric correction, R G B
    double sharpness = 0;                          // Laplacian variance of the mouth region
    std::vector<Finding> findings;
    synth::RgbaImage thumbnail;  // the upright photo, small
};

struct BuildReport {
    std::string presenter, consent, source, sessionDir;
    std::vector<PhotoReport> photos;  // the base face first, then visemes in canonical order
    std::vector<Finding> general;
    double seconds = 0;
    // Where the base face lies in the base photo (upright): its (0, 0) at (faceX, faceY) of the
    // photo reduced by faceFactor.
    int faceX = 0, faceY = 0, faceFactor = 1;
    bool fromPortrait = false;  // sessionDir is then the portrait, and the other rows were made
    bool failed() const;
    int count(Severity severity) const;
};

struct BuildResult {
    synth::ImageBase base;  // empty when the report failed
    BuildReport report;
};

// core::InputError for what stops a build before it starts (no consent); everything found in
// the photos is in the report, and the build fails (no base) on any Error finding.
BuildResult buildBase(const PhotoSession& session, const BuildOptions& options,
                      const LandmarkDetector& detector, const synth::PhoneticTables& tables);

std::string reportText(const BuildReport& report);
// One page: the findings, and a row per photo with its thumbnail and the registered crop.
std::string reportHtml(const BuildReport& report, const synth::ImageBase& base,
                       const synth::PhoneticTables& tables);

// Refuses (core::InputError) an output folder that exists and is not empty, unless `force` and
// it is an image base; a file in its place always. Called before the build, and again by
// writeBuild.
void checkOutputFolder(const std::filesystem::path& out, bool force);

// The base, contact-sheet.png (the crops with their anchors, the consent printed) and
// report.txt / report.html into `out`, by way of a temporary folder renamed at the end.
void writeBuild(const BuildResult& result, const synth::PhoneticTables& tables,
                const std::filesystem::path& out, bool force);

}  // namespace rosto::photo_builder
