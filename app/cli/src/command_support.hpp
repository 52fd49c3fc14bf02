#pragma once

// What the subcommands share: their streams, the options several of them take, and loading the
// inputs every command needs.

#include <CLI/CLI.hpp>

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rosto/dialogue/script.hpp"
#include "rosto/espeak/espeak_speech.hpp"
#include "rosto/synth/image_base.hpp"
#include "rosto/synth/phonetic_tables.hpp"
#include "rosto/synth/transcription.hpp"

namespace rosto::cli {

// The streams a command reads and writes: injected, so tests run the CLI in-process.
struct Io {
    std::istream& in;
    std::ostream& out;
    std::ostream& err;
    bool errIsTerminal = false;  // a progress bar may be drawn on `err`
};

// Validators whose messages say what was expected and what was found: "expected EXPECTED,
// found 'VALUE'". Numbers are plain decimals (no sign, exponent, inf or nan).
CLI::Validator decimalWhere(std::function<bool(double)> accept, const std::string& expected);
// A decimal in (low, high].
CLI::Validator decimalBetween(double low, double high, const std::string& expected);
// --fps of every command that makes frames: core::kMinFps to core::kMaxFps.
CLI::Validator fpsRange();
CLI::Validator oneOf(const std::vector<std::string>& values);
// WIDTHxHEIGHT of a video, 16x16 to 7680x4320; parseVideoSize rounds down to even numbers.
CLI::Validator videoSize();
std::pair<int, int> parseVideoSize(const std::string& value);

// --phones FILE | --textgrid FILE | --text "..." ('-' reads standard input).
struct TranscriptionOptions {
    std::string phones;
    std::string textgrid;
    std::string text;
    CLI::Option* phonesOption = nullptr;
    CLI::Option* textgridOption = nullptr;
    CLI::Option* textOption = nullptr;

    // `withText`: --text speaks the text with eSpeak NG and takes its phones.
    void addTo(CLI::App& command, bool withText);
    int given() const;
    // Exactly one was given (InputError otherwise); reads and parses it. --text is spoken with
    // the voice of the base in `baseDir` (the built-in presenter when empty).
    synth::Transcription read(const Io& io, const std::string& baseDir = "") const;
};

// --tables FILE: another copy of the phonetic tables, into `file`.
// --still-head: the head kept still, as the kiosk's head_motion = off.
void addHeadMotionOption(CLI::App& command, bool& still);
void addTablesOption(CLI::App& command, std::string& file);
// The tables of `file`, or those of the data folder when it is empty.
synth::PhoneticTables loadTables(const std::string& file);

// The image base of `dir`, or the built-in presenter when it is empty.
synth::ImageBase loadBase(const std::string& dir, const synth::PhoneticTables& tables);

// Voice settings from the data folder's settings.conf (file:line errors on bad values).
espeak::VoiceSettings loadVoiceSettings();

// The pt-BR normaliser of the data folder, shared by every speech the process makes.
std::shared_ptr<const tts_bridge::Normalizer> loadNormalizer();

// The voice of the image base in `dir` (the built-in presenter when empty; none when it is not
// there): the face and the voice go together.
synth::PresenterVoice voiceOf(const std::string& dir);

// eSpeak NG with the data folder's settings and normaliser, the presenter's voice over the
// settings', warnings to `io.err`.
// `rateFactor` scales the configured rate (a script's voice rate, lip-reading mode), within
// eSpeak NG's 80-450 words a minute.
espeak::EspeakSpeech makeSpeech(const Io& io, const synth::PresenterVoice& voice,
                                double rateFactor = 1.0);

// Loads a dialogue script and writes every diagnostic (errors and warnings) to `err`; the
// script when it has no error.
std::optional<dialogue::Script> loadScriptReporting(const std::string& file, std::ostream& err);

// Refuses to replace what the user has: an existing file unless `force`, and always a folder.
void checkCanWrite(const std::filesystem::path& file, bool force);

}  // namespace rosto::cli
