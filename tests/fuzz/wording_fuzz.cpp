// The attendant's own words (/etc/rosto/wording.conf, edited by hand on a terminal).
#include "fuzz.hpp"
#include "rosto/core/text.hpp"
#include "rosto/dialogue/wording.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return rosto::fuzz::expectInputErrorOnly([&] {
        const std::string name = "/etc/rosto/wording.conf";
        rosto::dialogue::parseWording(
            rosto::core::text::decodeTextFile(std::string(rosto::fuzz::bytesOf(data, size)), name),
            name);
    });
}
