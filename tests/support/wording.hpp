#pragma once

// The attendant's own words shipped in config/, loaded once per test executable.

#include <string>

#include "rosto/dialogue/wording.hpp"

namespace rosto::test {

inline const dialogue::Wording& shippedWording() {
    static const dialogue::Wording wording =
        dialogue::loadWording(std::string(ROSTO_SOURCE_CONFIG_DIR) + "/wording.conf");
    return wording;
}

}  // namespace rosto::test
