#pragma once

// The articulatory posture of each viseme of the built-in presenter (the data file
// config/presenter/postures.txt).

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "rosto/synth/phonetic_tables.hpp"

namespace rosto::presenter {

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

// One posture per viseme of `tables`, indexed by VisemeId; InputError (file:line)
// when a line is malformed, a value out of range, or a viseme missing or repeated.
std::vector<Posture> loadPostures(const std::filesystem::path& file,
                                  const synth::PhoneticTables& tables);
// The same from the file's decoded text; `name` is the file named in errors.
std::vector<Posture> parsePostures(std::string_view content, const std::string& name,
                                   const synth::PhoneticTables& tables);

}  // namespace rosto::presenter
