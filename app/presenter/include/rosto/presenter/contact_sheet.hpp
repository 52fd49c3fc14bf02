#pragma once

#include <filesystem>
#include <string>

#include "rosto/synth/image_base.hpp"
#include "rosto/synth/phonetic_tables.hpp"

namespace rosto::presenter {

struct ContactSheetOptions {
    // the anchors drawn on each viseme (P1-P5 red, the others blue), and the edge of the mouth's
    // opening its key image marks (green)
    bool anchors = false;
    std::string note;  // printed under the grid (the base's consent), wrapped
};

// All visemes of `base`, composited on the face and labelled with index and name, as one PNG
// (written atomically).
void writeContactSheet(const synth::ImageBase& base, const synth::PhoneticTables& tables,
                       const std::filesystem::path& file, const ContactSheetOptions& options = {});

}  // namespace rosto::presenter
