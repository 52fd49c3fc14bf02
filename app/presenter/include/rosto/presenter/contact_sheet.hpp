#pragma once

#include <filesystem>

#include "rosto/synth/image_base.hpp"
#include "rosto/synth/phonetic_tables.hpp"

namespace rosto::presenter {

// All visemes of `base`, composited on the face and labelled with index and name, as one PNG
// (written atomically).
void writeContactSheet(const synth::ImageBase& base, const synth::PhoneticTables& tables,
                       const std::filesystem::path& file);

}  // namespace rosto::presenter
