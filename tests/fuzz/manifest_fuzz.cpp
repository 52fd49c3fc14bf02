// An image base's manifest, read beside the built-in presenter's own images (copied once into a
// temporary folder), so that the fields, the files they name and the semantic checks are all
// reached. The presenter is the one the main build made (ROSTO_PRESENTER_DIR, set by
// tools/fuzz.sh): the fuzzing build does not build the program.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "fuzz.hpp"
#include "rosto/synth/image_base.hpp"
#include "rosto/synth/phonetic_tables.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    namespace fs = std::filesystem;
    static const auto tables = rosto::synth::PhoneticTables::load(
        std::string(ROSTO_SOURCE_CONFIG_DIR) + "/phonetics/pt-br.visemes");
    static const fs::path dir = [] {
        const fs::path d =
            fs::temp_directory_path() / ("rosto-fuzz-manifest-" + std::to_string(getpid()));
        fs::remove_all(d);
        const char* presenter = std::getenv("ROSTO_PRESENTER_DIR");
        fs::copy(presenter != nullptr ? presenter : ROSTO_BUILT_PRESENTER_DIR, d,
                 fs::copy_options::recursive);
        return d;
    }();
    std::ofstream(dir / rosto::synth::kManifestName, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return rosto::fuzz::expectInputErrorOnly([&] { rosto::synth::loadImageBase(dir, tables); });
}
