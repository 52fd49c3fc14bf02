#pragma once

// The built-in presenter: a face drawn with Cairo from an articulatory posture per viseme
// (config/presenter/postures.txt), so the product talks with no photo session. Anchors and the
// mask come from the same geometry that draws the mouth.

#include <filesystem>
#include <vector>

#include "rosto/synth/image_base.hpp"
#include "rosto/synth/phonetic_tables.hpp"

namespace rosto::app {

struct Posture {
    double jaw = 0;       // jaw opening, 0..1
    double aperture = 0;  // lip opening, 0..1 (0 = closed)
    double width = 1;     // mouth width relative to rest
    double round = 0;     // protrusion / rounding, 0..1
    double upper = 0;     // upper teeth visible, 0..1
    double lower = 0;     // lower teeth visible, 0..1
    double tip = 0;       // tongue tip raised, 0..1
    double tuck = 0;      // lower lip under the upper teeth, 0..1
};

// One posture per viseme of `tables`, indexed by VisemeId; InputError (file:line) when a line is
// malformed, a value out of range, or a viseme missing or repeated.
std::vector<Posture> loadPostures(const std::filesystem::path& file, const PhoneticTables& tables);

// Mouth geometry of a posture, in face pixels.
struct MouthGeometry {
    double centreX = 0;
    double lipLineY = 0;   // where the lips meet when closed
    double halfWidth = 0;  // corner to centre
    double cornerY = 0;
    double upperOuterY = 0;  // at the centre: P1
    double upperInnerY = 0;
    double lowerInnerY = 0;
    double lowerOuterY = 0;  // at the centre: P2
    double chinY = 0;        // lowest point of the chin: P5
    double jawDrop = 0;
};
MouthGeometry mouthGeometry(const Posture& posture);

struct PresenterSize {
    int faceWidth = 600;
    int faceHeight = 800;
    int cropX = 170;
    int cropY = 465;
    int cropWidth = 260;
    int cropHeight = 260;
};

ImageBase makePresenter(const PhoneticTables& tables, const std::vector<Posture>& postures);

// `rosto make-presenter --out DIR`
int commandMakePresenter(const std::vector<std::string>& args, std::ostream& out);

}  // namespace rosto::app
