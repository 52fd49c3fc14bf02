// PNG decoding as an image base's face, mask and visemes are read.
#include "fuzz.hpp"
#include "rosto/synth/png_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return rosto::fuzz::expectInputErrorOnly(
        [&] { rosto::synth::decodePngRgba(rosto::fuzz::bytesOf(data, size), "fuzz"); });
}
