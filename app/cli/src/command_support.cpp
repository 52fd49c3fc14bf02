#include "command_support.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <system_error>

#include "data_paths.hpp"
#include "rosto/core/error.hpp"
#include "rosto/core/file_io.hpp"
#include "rosto/core/frame_rate.hpp"
#include "rosto/core/log.hpp"
#include "rosto/core/text.hpp"

namespace rosto::cli {

CLI::Validator decimalWhere(std::function<bool(double)> accept, const std::string& expected) {
    return CLI::Validator(
        [accept = std::move(accept), expected](std::string& value) -> std::string {
            const auto v = core::text::parseDecimal(value);
            if (v && accept(*v)) {
                return {};
            }
            return "expected " + expected + ", found '" + value + "'";
        },
        "");
}

CLI::Validator decimalBetween(double low, double high, const std::string& expected) {
    return decimalWhere([low, high](double v) { return v > low && v <= high; }, expected);
}

CLI::Validator fpsRange() {
    return decimalWhere([](double v) { return core::validFps(v); },
                        "frames per second as a number from " + std::to_string(core::kMinFps) +
                            " to " + std::to_string(core::kMaxFps));
}

CLI::Validator oneOf(const std::vector<std::string>& values) {
    std::string expected;
    for (size_t i = 0; i < values.size(); ++i) {
        expected += (i == 0 ? "" : i + 1 == values.size() ? " or " : ", ") + values[i];
    }
    return CLI::Validator(
        [values, expected](std::string& value) -> std::string {
            for (const auto& v : values) {
                if (v == value) {
                    return {};
                }
            }
            return "expected " + expected + ", found '" + value + "'";
        },
        "");
}

namespace {

std::optional<std::pair<int, int>> videoSizeOf(const std::string& value) {
    const auto x = value.find('x');
    if (x == std::string::npos) {
        return std::nullopt;
    }
    const auto w = core::text::parseDecimal(value.substr(0, x));
    const auto h = core::text::parseDecimal(value.substr(x + 1));
    if (!w || !h || *w < 16 || *h < 16 || *w > 7680 || *h > 4320 || *w != std::floor(*w) ||
        *h != std::floor(*h)) {
        return std::nullopt;
    }
    return std::pair<int, int>{static_cast<int>(*w) & ~1, static_cast<int>(*h) & ~1};
}

}  // namespace

CLI::Validator videoSize() {
    return CLI::Validator(
        [](std::string& value) -> std::string {
            return videoSizeOf(value) ? std::string()
                                      : "expected WIDTHxHEIGHT in pixels from 16x16 to "
                                        "7680x4320, like 1280x720, found '" +
                                            value + "'";
        },
        "");
}

std::pair<int, int> parseVideoSize(const std::string& value) {
    const auto size = videoSizeOf(value);
    if (!size) {
        throw core::InputError("--size: expected WIDTHxHEIGHT in pixels, found '" + value + "'");
    }
    return *size;
}

void TranscriptionOptions::addTo(CLI::App& command, bool withText) {
    phonesOption = command.add_option(
        "--phones", phones,
        "plain phone list: one 'PHONE DURATION_MS' per line ('-' reads standard input)");
    phonesOption->type_name("FILE");
    textgridOption = command.add_option(
        "--textgrid", textgrid,
        "Praat TextGrid: the tier 'phones' or 'phone', else the first interval tier");
    textgridOption->type_name("FILE");
    if (withText) {
        textOption = command.add_option(
            "--text", text, "speak the text with eSpeak NG (pt-br) and use its timed phones");
        textOption->type_name("\"...\"");
    }
}

int TranscriptionOptions::given() const {
    const auto count = [](const CLI::Option* o) { return o != nullptr && o->count() > 0 ? 1 : 0; };
    return count(phonesOption) + count(textgridOption) + count(textOption);
}

synth::Transcription TranscriptionOptions::read(const Io& io, const std::string& baseDir) const {
    if (given() != 1) {
        throw core::InputError(std::string("give exactly one of --phones FILE, --textgrid FILE") +
                               (textOption != nullptr ? " or --text \"...\"" : ""));
    }
    if (textOption != nullptr && textOption->count() > 0) {
        return makeSpeech(io, voiceOf(baseDir)).speak(text).phones;
    }
    const bool plain = phonesOption->count() > 0;
    const std::string& path = plain ? phones : textgrid;
    const std::string bytes = path == "-" ? std::string(std::istreambuf_iterator<char>(io.in),
                                                        std::istreambuf_iterator<char>())
                                          : core::readFile(path);
    const std::string name = synth::displayName(path);
    return plain ? synth::parsePlainPhones(bytes, name) : synth::parseTextGrid(bytes, name);
}

void addTablesOption(CLI::App& command, std::string& file) {
    command
        .add_option("--tables", file,
                    "phonetic tables to use instead of the data folder's phonetics/pt-br.visemes")
        ->type_name("FILE");
}

void addHeadMotionOption(CLI::App& command, bool& still) {
    command.add_flag("--still-head", still,
                     "keep the head and the eyes still (only the mouth moves): the frames as "
                     "before the head moved with the speech");
}

synth::PhoneticTables loadTables(const std::string& file) {
    return synth::PhoneticTables::load(file.empty() ? requireConfigDir() / kTablesRelativePath
                                                    : std::filesystem::path(file));
}

synth::ImageBase loadBase(const std::string& dir, const synth::PhoneticTables& tables) {
    return synth::loadImageBase(
        dir.empty() ? requireBuiltInPresenter() : std::filesystem::path(dir), tables);
}

espeak::VoiceSettings loadVoiceSettings() {
    const auto path = operatorFile(kSettingsRelativePath);
    const std::string name = path.string();
    return espeak::parseVoiceSettings(core::text::decodeTextFile(core::readFile(path), name), name);
}

std::shared_ptr<const tts_bridge::Normalizer> loadNormalizer() {
    return std::make_shared<const tts_bridge::Normalizer>(
        tts_bridge::Normalizer::load(requireConfigDir() / kNormalizerRelativePath));
}

synth::PresenterVoice voiceOf(const std::string& dir) {
    if (!dir.empty()) {
        return synth::loadPresenterVoice(dir);
    }
    const auto builtIn = findBuiltInPresenter();
    return builtIn ? synth::loadPresenterVoice(*builtIn) : synth::PresenterVoice{};
}

espeak::EspeakSpeech makeSpeech(const Io& io, const synth::PresenterVoice& voice,
                                double rateFactor) {
    espeak::VoiceSettings settings = loadVoiceSettings();
    settings.rateWpm =
        std::clamp(static_cast<int>(std::lround(settings.rateWpm * rateFactor)), 80, 450);
    if (!voice.variant.empty()) {
        settings.variant = voice.variant;
    }
    if (voice.pitch >= 0) {
        settings.pitch = voice.pitch;
    }
    return espeak::EspeakSpeech(loadNormalizer(), settings, core::warningsTo(io.err));
}

std::optional<dialogue::Script> loadScriptReporting(const std::string& file, std::ostream& err) {
    dialogue::LoadResult result = dialogue::loadScript(file);
    for (const auto& d : result.diagnostics) {
        err << d.format() << '\n';
    }
    return std::move(result.script);
}

void checkCanWrite(const std::filesystem::path& file, bool force) {
    std::error_code ec;
    if (std::filesystem::is_directory(file, ec)) {
        throw core::InputError(file.string(), 0, "is a folder, expected a file name");
    }
    if (std::filesystem::exists(file, ec) && !force) {
        throw core::InputError(file.string(), 0,
                               "already exists; refusing to overwrite it (use --force)");
    }
}

}  // namespace rosto::cli
