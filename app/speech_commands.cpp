// rosto phones / say / normalize: the speech side of the command line.

#include <iostream>
#include <sstream>

#include "cli_support.hpp"
#include "commands.hpp"
#include "rosto/synth/text.hpp"
#include "rosto/tts/normalize.hpp"
#include "rosto/tts/wav.hpp"

namespace rosto::app {

namespace {

std::string textArgument(const Options& options, const std::string& command) {
    if (options.positional().empty() && !options.has("--text")) {
        throw InputError(command + ": give the text to say, e.g. rosto " + command +
                         " \"Bom dia!\"");
    }
    return options.has("--text") ? *options.get("--text") : options.positional().front();
}

}  // namespace

std::string formatPlainPhones(const Transcription& t) {
    std::ostringstream text;
    for (const auto& p : t.phones) {
        text << p.symbol << '\t' << text::formatMs(p.durationMs) << '\n';
    }
    return text.str();
}

int commandPhones(const std::vector<std::string>& args, std::istream& in, std::ostream& out) {
    const Options options(args, 1, {{"--text", true}, {"--phones", true}, {"--textgrid", true}});
    out << formatPlainPhones(readTranscription(options, in));
    return 0;
}

int commandSay(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    const Options options(args, 1, {{"--text", true}, {"--wav", true}, {"--force", false}}, 1);
    const std::string text = textArgument(options, "say");
    if (!options.has("--wav")) {
        throw InputError("say: give --wav OUT.wav (where to write the audio)");
    }
    const std::filesystem::path wav = *options.get("--wav");
    checkCanWrite(wav, options.has("--force"));
    tts::EspeakSpeech speech(loadVoiceSettings(), warningsTo(err));
    const Utterance u = speech.speak(text);
    tts::writeWav(wav, u.sampleRate, u.samples);
    out << wav.string() << ": " << text::formatMs(u.audioMs()) << " ms, " << u.sampleRate << " Hz, "
        << u.phones.phones.size() << " phones, " << u.words.size() << " words\n";
    return 0;
}

int commandNormalize(const std::vector<std::string>& args, std::ostream& out) {
    const Options options(args, 1, {{"--text", true}}, 1);
    out << tts::normalize(textArgument(options, "normalize")).text << '\n';
    return 0;
}

}  // namespace rosto::app
