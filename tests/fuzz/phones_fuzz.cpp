// The plain phone list, then the viseme track built from what it read.
#include "fuzz.hpp"
#include "rosto/synth/phonetic_tables.hpp"
#include "rosto/synth/transcription.hpp"
#include "rosto/synth/viseme_track.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const auto tables = rosto::synth::PhoneticTables::load(
        std::string(ROSTO_SOURCE_CONFIG_DIR) + "/phonetics/pt-br.visemes");
    return rosto::fuzz::expectInputErrorOnly([&] {
        const auto t = rosto::synth::parsePlainPhones(rosto::fuzz::bytesOf(data, size), "fuzz");
        rosto::synth::buildVisemeTrack(t, tables);
    });
}
