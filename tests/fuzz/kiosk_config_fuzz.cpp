// The operator's kiosk.conf (/etc/rosto/kiosk.conf, edited by hand on a terminal).
#include "fuzz.hpp"
#include "rosto/core/text.hpp"
#include "rosto/kiosk/kiosk_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return rosto::fuzz::expectInputErrorOnly([&] {
        const std::string name = "/etc/rosto/kiosk.conf";
        rosto::kiosk::parseKioskConfig(
            rosto::core::text::decodeTextFile(std::string(rosto::fuzz::bytesOf(data, size)), name),
            name);
    });
}
