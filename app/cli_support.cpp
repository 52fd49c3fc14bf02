#include "cli_support.hpp"

#include <iostream>
#include <iterator>
#include <stdexcept>

#include "config_paths.hpp"

namespace rosto::app {

std::filesystem::path requireConfigDir() {
    const auto dir = findConfigDir();
    if (!dir) {
        throw std::runtime_error(
            "cannot find the data folder (config/phonetics/pt-br.visemes next to the program); "
            "set ROSTO_CONFIG_DIR or pass --tables FILE");
    }
    return *dir;
}

PhoneticTables loadTables(const Options& options) {
    if (const auto path = options.get("--tables")) {
        return PhoneticTables::load(*path);
    }
    return PhoneticTables::load(requireConfigDir() / kTablesRelativePath);
}

Transcription readTranscription(const Options& options, std::istream& in) {
    const bool phones = options.has("--phones");
    const bool textgrid = options.has("--textgrid");
    if (phones == textgrid) {
        throw InputError("give exactly one of --phones FILE or --textgrid FILE");
    }
    const std::string path = *options.get(phones ? "--phones" : "--textgrid");
    std::string bytes;
    if (path == "-") {
        bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    } else {
        bytes = readInputFile(path);
    }
    const std::string name = displayName(path);
    return phones ? parsePlainPhones(bytes, name) : parseTextGrid(bytes, name);
}

}  // namespace rosto::app
