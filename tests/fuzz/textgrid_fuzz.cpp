// Praat TextGrid, long and short format, UTF-8 and UTF-16.
#include "fuzz.hpp"
#include "rosto/synth/transcription.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return rosto::fuzz::expectInputErrorOnly(
        [&] { rosto::synth::parseTextGrid(rosto::fuzz::bytesOf(data, size), "fuzz"); });
}
