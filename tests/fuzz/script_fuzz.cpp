// Dialogue scripts (YAML) with their validation.
#include "fuzz.hpp"
#include "rosto/dialogue/script.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return rosto::fuzz::expectInputErrorOnly([&] {
        rosto::dialogue::parseScript(std::string(rosto::fuzz::bytesOf(data, size)), "fuzz.yaml",
                                     std::string(ROSTO_SOURCE_CONFIG_DIR) + "/scripts");
    });
}
