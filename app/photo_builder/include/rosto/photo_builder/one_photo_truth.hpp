#pragma once

// The one-portrait presenter measured against a truth: the built-in presenter can be drawn at
// every posture, so a base built from its rest face alone (buildFromPortrait, the photo's way:
// colours from the picture, never the drawing's) is compared viseme by viseme with the
// presenter's own drawing of that viseme.

#include <filesystem>
#include <string>
#include <vector>

#include "rosto/photo_builder/base_builder.hpp"

namespace rosto::photo_builder {

struct OnePhotoViseme {
    std::string name;
    double psnrDb = 0;     // inside the drawing's mask, weighted by it
    double contourPx = 0;  // mean distance of the made outer lip points to the drawn contour
};

struct OnePhotoFigures {
    std::vector<OnePhotoViseme> visemes;  // the tables' order, the rest viseme's included
    // over the made visemes: all but the rest one, which is the portrait itself
    size_t made = 0;
    double meanPsnrDb = 0, worstPsnrDb = 0, meanContourPx = 0;
    double restContourPx = 0;  // the rest face's lip points against the drawing
    std::string worst;
    // The four worst visemes, a row each: made | drawn | difference (x4), the mouth's crop.
    synth::RgbaImage sheet;
    std::vector<std::string> sheetRows;
    BuildReport report;  // of the build from the rest face
};

// Draws the built-in presenter from `postures`, writes its rest face into `workDir` (a new or
// empty folder), builds from it and measures. With `drawnLipPoints` the 20 mouth points are the
// drawing's own (as hand points), so the figures measure the method rather than dlib's lips;
// else all 68 are dlib's. core::InputError when the build fails.
OnePhotoFigures measureOnePhoto(const std::filesystem::path& postures,
                                const synth::PhoneticTables& tables,
                                const LandmarkDetector& detector,
                                const std::filesystem::path& workDir, bool drawnLipPoints);

// "one-photo: visemes=33 mean_psnr_db=… worst_psnr_db=… worst=… mean_contour_px=…"
std::string onePhotoLine(const OnePhotoFigures& f);

}  // namespace rosto::photo_builder
