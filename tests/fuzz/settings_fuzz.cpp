// The data folder's settings.conf (edited by hand on a terminal).
#include "fuzz.hpp"
#include "rosto/core/text.hpp"
#include "rosto/espeak/voice_settings.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return rosto::fuzz::expectInputErrorOnly([&] {
        const std::string name = "settings.conf";
        rosto::espeak::parseVoiceSettings(
            rosto::core::text::decodeTextFile(std::string(rosto::fuzz::bytesOf(data, size)), name),
            name);
    });
}
