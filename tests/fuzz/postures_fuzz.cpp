// The built-in presenter's postures (config/presenter/postures.txt), against the real tables.
#include "fuzz.hpp"
#include "rosto/core/text.hpp"
#include "rosto/presenter/postures.hpp"
#include "rosto/synth/phonetic_tables.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const auto tables = rosto::synth::PhoneticTables::load(
        std::string(ROSTO_SOURCE_CONFIG_DIR) + "/phonetics/pt-br.visemes");
    return rosto::fuzz::expectInputErrorOnly([&] {
        const std::string name = "postures.txt";
        rosto::presenter::parsePostures(
            rosto::core::text::decodeTextFile(std::string(rosto::fuzz::bytesOf(data, size)), name),
            name, tables);
    });
}
