#pragma once

// The phonetic tables shipped in config/, loaded once per test executable.

#include <string>

#include "rosto/synth/phonetic_tables.hpp"

namespace rosto::test {

inline const synth::PhoneticTables& shippedTables() {
    static const synth::PhoneticTables tables = synth::PhoneticTables::load(
        std::string(ROSTO_SOURCE_CONFIG_DIR) + "/phonetics/pt-br.visemes");
    return tables;
}

}  // namespace rosto::test
