// The normaliser on any text: numbers, amounts, dates, codes, abbreviations, with the shipped
// rules. The first byte chooses: even, the text; odd, the rest as a rules file.
#include "fuzz.hpp"
#include "rosto/tts_bridge/normalize.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const auto shipped = rosto::tts_bridge::Normalizer::load(
        std::string(ROSTO_SOURCE_CONFIG_DIR) + "/speech/pt-br.normalizer");
    if (size == 0) {
        return 0;
    }
    const auto rest = rosto::fuzz::bytesOf(data + 1, size - 1);
    return rosto::fuzz::expectInputErrorOnly([&] {
        if (data[0] % 2 == 0) {
            shipped.normalize(rest);
        } else {
            rosto::tts_bridge::Normalizer::parse(rest, "fuzz").normalize("R$ 12,50 às 9h30");
        }
    });
}
