#pragma once

// A photo session as a folder: which photo is the base face and which shows each viseme, and the
// points marked by hand where detection fails.

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rosto/photo_builder/landmarks.hpp"
#include "rosto/synth/phonetic_tables.hpp"

namespace rosto::photo_builder {

// The manifest a session folder may hold instead of naming its files.
inline constexpr const char* kSessionManifest = "photos.txt";

struct PhotoSession {
    std::filesystem::path dir;
    std::filesystem::path base;                  // the base face: neutral, mouth closed
    std::vector<std::filesystem::path> visemes;  // one per viseme, indexed by VisemeId
    std::filesystem::path eyesClosed;            // optional: the eyes shut, for blinking
    std::filesystem::path smile;                 // optional: a smile, for the sitter's own
    std::vector<std::string> notUsed;            // files of the folder left out, and why
};

// Reads PHOTOS_DIR. Without a manifest the file names say what each photo is: base.jpg, then
// 01.jpg…34.jpg (1.jpg also) or the visemes' names (p1.jpg, ʃ2.png, a.jpeg; the rest pose also
// rest.jpg or repouso.jpg), JPEG or PNG; optionally eyes-closed.jpg (or olhos-fechados.jpg), the
// neutral face with the eyes shut, for blinking, and smile.jpg (or sorriso.jpg), a smile with the
// lips closed, for the size of the presenter's smile. With photos.txt, its lines say it: "base
// FILE", "eyes-closed FILE", "smile FILE" and "VISEME FILE" (VISEME a number or a name), ';'
// starting a comment line.
// One core::InputError lists every problem: a missing base face, every missing viseme by number and
// name, a viseme given twice, a manifest line that is malformed or names a file that is not there.
PhotoSession readSession(const std::filesystem::path& dir, const synth::PhoneticTables& tables);

// How the session's messages and the build report name viseme v's photo: "07 <t2>".
std::string visemeLabel(const synth::PhoneticTables& tables, synth::VisemeId v);

// Points marked by hand, by photo file name (without folder): the `rosto landmarks` format,
// "file<TAB>point<TAB>x<TAB>y" with points 1-68 and an optional header line. A point given
// replaces the detected one; a photo where no face is found needs all 68.
using MarkedPoints = std::array<std::optional<synth::Point2>, kLandmarks>;
using HandPoints = std::map<std::string, MarkedPoints>;

// core::InputError naming the file and line of a malformed row, a point outside 1-68, a
// coordinate that is not a finite number within ±100000, or a point given twice.
HandPoints readHandPoints(const std::filesystem::path& file);

}  // namespace rosto::photo_builder
