#include "cli_support.hpp"

#include <iostream>
#include <iterator>
#include <stdexcept>

#include "config_paths.hpp"
#include "rosto/synth/text.hpp"

namespace rosto::app {

std::filesystem::path builtInPresenterOrThrow() {
    const auto dir = findBuiltInPresenter();
    if (!dir) {
        throw std::runtime_error(
            "the built-in presenter was not found (it is made at build time in build/presenter); "
            "pass --base DIR "
            "or set ROSTO_PRESENTER_DIR");
    }
    return *dir;
}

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
    const int given = options.has("--phones") + options.has("--textgrid") + options.has("--text");
    if (given != 1) {
        throw InputError("give exactly one of --phones FILE, --textgrid FILE or --text \"...\"");
    }
    if (const auto text = options.get("--text")) {
        tts::EspeakSpeech speech(loadVoiceSettings(), warningsTo(std::cerr));
        return speech.speak(*text).phones;
    }
    const bool phones = options.has("--phones");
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

tts::VoiceSettings loadVoiceSettings() {
    const auto path = requireConfigDir() / kSettingsRelativePath;
    const std::string name = path.string();
    const std::string content = text::decodeTextFile(readInputFile(name), name);
    tts::VoiceSettings settings;
    for (const auto& line : text::statementLines(content)) {
        const std::string_view body = line.text;
        const auto fields = text::splitFields(body);
        if (fields.size() != 2) {
            throw InputError(name, line.number, "expected 'KEY VALUE'");
        }
        const std::string key(fields[0]);
        const std::string value(fields[1]);
        const auto number = [&](int low, int high) {
            const auto v = text::parseDecimal(value);
            if (!v || *v < low || *v > high || *v != static_cast<int>(*v)) {
                throw InputError(name, line.number,
                                 key + ": expected a whole number from " + std::to_string(low) +
                                     " to " + std::to_string(high) + ", found '" + value + "'");
            }
            return static_cast<int>(*v);
        };
        if (key == "voice") {
            if (value != "pt-br") {
                throw InputError(
                    name, line.number,
                    "voice: only 'pt-br' (Brazilian Portuguese) is supported, found '" + value +
                        "' ('pt' is European Portuguese)");
            }
            settings.voice = value;
        } else if (key == "rate") {
            settings.rateWpm = number(80, 450);
        } else if (key == "pitch") {
            settings.pitch = number(0, 100);
        } else if (key == "volume") {
            settings.volume = number(0, 200);
        } else {
            throw InputError(
                name, line.number,
                "unknown setting '" + key + "'; expected voice, rate, pitch or volume");
        }
    }
    return settings;
}

WarningSink warningsTo(std::ostream& err) {
    return [&err](const std::string& message) { err << "rosto: warning: " << message << '\n'; };
}

}  // namespace rosto::app
