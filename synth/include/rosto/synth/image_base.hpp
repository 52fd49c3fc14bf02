#pragma once

// The image base of docs/system.md: a base face, one registered mouth-and-chin crop per viseme with
// its anchors, and the transparency mask. On disk it is a folder with a text manifest; the
// format is documented in docs/image-base.md.

#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rosto/synth/image.hpp"
#include "rosto/synth/phonetic_tables.hpp"
#include "rosto/synth/presenter_voice.hpp"

namespace rosto::synth {

inline constexpr int kImageBaseFormatVersion = 1;
// The most anchors a base may name: the RBF system is (n + 3)², solved per frame.
inline constexpr size_t kMaxAnchors = 64;
inline constexpr const char* kManifestName = "manifest.txt";

struct MouthImage {
    RgbaImage image;              // crop-sized
    std::vector<Point2> anchors;  // crop pixel coordinates, in the order of anchorNames
};

// How a face smiles, in distances between its eyes: how far each corner of the mouth goes out
// and up, and the lower lids up. The defaults are an average face's; a photo session with a
// smiling photo measures the sitter's own (docs/photo-session.md).
struct SmileShape {
    double out = 0.045, up = 0.06, lids = 0.016;
};
inline constexpr double kMaxSmileShift = 0.15;  // beyond: not this face's smile

struct ImageBase {
    std::string presenter;
    PresenterVoice voice;
    std::string source;
    std::string consent;
    std::vector<std::string> anchorNames;  // "P1".."P5" (more are allowed)
    RgbaImage face;
    int cropX = 0;  // top-left corner of the mouth-and-chin crop in face coordinates
    int cropY = 0;
    GreyImage mask;                  // crop-sized, 255 = viseme fully visible
    std::vector<MouthImage> mouths;  // one per viseme, indexed by the tables' VisemeId
    // Optional: the eye region with the eyes closed, for blinking, and where it goes on the face.
    RgbaImage eyesClosed;
    int eyesX = 0;
    int eyesY = 0;
    // Optional: the sitter's own smile (the manifest's `smile`); none: the defaults.
    std::optional<SmileShape> smile;

    int cropWidth() const { return mask.width; }
    int cropHeight() const { return mask.height; }
    // Where the anchor `name` ("P3") is in every viseme's anchors; nullopt when the base has none.
    std::optional<size_t> anchorIndex(std::string_view name) const {
        const auto it = std::find(anchorNames.begin(), anchorNames.end(), name);
        return it == anchorNames.end()
                   ? std::nullopt
                   : std::optional<size_t>(static_cast<size_t>(it - anchorNames.begin()));
    }
    size_t memoryBytes() const;
};

// Loads and validates a base folder against the visemes of `tables`. Every problem found is
// reported (file and field) in one InputError; nothing is returned unless all is valid.
ImageBase loadImageBase(const std::filesystem::path& dir, const PhoneticTables& tables);

// Checks an in-memory base the way the loader does; returns the problems (empty when valid).
std::vector<std::string> validateImageBase(const ImageBase& base, const PhoneticTables& tables);

// Writes a base folder (manifest, face, mask, visemes/NN.png). Refuses a non-empty folder.
void saveImageBase(const ImageBase& base, const PhoneticTables& tables,
                   const std::filesystem::path& dir);

}  // namespace rosto::synth
