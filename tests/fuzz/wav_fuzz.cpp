// RIFF/WAVE as recorded speech brings it.
#include "fuzz.hpp"
#include "rosto/tts_bridge/wav.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return rosto::fuzz::expectInputErrorOnly(
        [&] { rosto::tts_bridge::parseWav(rosto::fuzz::bytesOf(data, size), "fuzz"); });
}
