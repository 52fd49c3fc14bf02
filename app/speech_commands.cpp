// rosto phones / say / normalize: the speech side of the command line.

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

#include "audio_output.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "playback.hpp"
#include "rosto/synth/text.hpp"
#include "rosto/synth/viseme_track.hpp"
#include "rosto/tts/normalize.hpp"
#include "rosto/tts/recorded_speech.hpp"
#include "rosto/tts/wav.hpp"
#include "video_export.hpp"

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

namespace {

// "1280x720" → (1280, 720); even sizes only (yuv420p).
std::pair<int, int> parseSize(const std::string& value) {
    const auto x = value.find('x');
    const auto w = x == std::string::npos ? std::nullopt : text::parseDecimal(value.substr(0, x));
    const auto h = x == std::string::npos ? std::nullopt : text::parseDecimal(value.substr(x + 1));
    if (!w || !h || *w < 16 || *h < 16 || *w > 7680 || *h > 4320 || *w != std::floor(*w) ||
        *h != std::floor(*h)) {
        throw InputError("--size: expected WIDTHxHEIGHT in pixels, like 1280x720, found '" + value +
                         "'");
    }
    return {static_cast<int>(*w) & ~1, static_cast<int>(*h) & ~1};
}

// A progress bar on standard error when it is a terminal; nothing otherwise.
std::function<void(double)> progressBar(double durationMs) {
    if (!::isatty(STDERR_FILENO) || durationMs < 3000) {
        return {};
    }
    return [last = -1](double done) mutable {
        const int percent = static_cast<int>(done * 100);
        if (percent == last) {
            return;
        }
        last = percent;
        const int filled = percent * 30 / 100;
        std::fprintf(stderr, "\r  exporting [%s%s] %3d%%",
                     std::string(static_cast<size_t>(filled), '#').c_str(),
                     std::string(static_cast<size_t>(30 - filled), '.').c_str(), percent);
        if (percent == 100) {
            std::fprintf(stderr, "\n");
        }
        std::fflush(stderr);
    };
}

}  // namespace

int commandSay(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
               std::ostream& err) {
    const Options options(args, 1,
                          {{"--text", true},
                           {"--wav", true},
                           {"--out", true},
                           {"--play", false},
                           {"--force", false},
                           {"--base", true},
                           {"--fps", true},
                           {"--size", true},
                           {"--phones", true},
                           {"--textgrid", true},
                           {"--audio", true},
                           {"--barge-in-at", true},
                           {"--tables", true}},
                          1);
    const bool recorded = options.has("--audio");
    if (!options.has("--wav") && !options.has("--out") && !options.has("--play")) {
        throw InputError("say: give --wav OUT.wav, --out OUT.mp4 and/or --play");
    }
    if (recorded && !options.has("--phones") && !options.has("--textgrid")) {
        throw InputError("say: --audio WAV needs its timing: --phones FILE or --textgrid FILE");
    }
    if (!recorded && (options.has("--phones") || options.has("--textgrid"))) {
        throw InputError("say: --phones/--textgrid go with --audio WAV (recorded speech)");
    }
    const bool force = options.has("--force");
    for (const char* file : {"--wav", "--out"}) {
        if (const auto path = options.get(file)) {
            checkCanWrite(*path, force);
        }
    }
    int fps = 25;
    if (const auto value = options.get("--fps")) {
        if (*value != "25" && *value != "30") {
            throw InputError("--fps: expected 25 or 30, found '" + *value + "'");
        }
        fps = std::stoi(*value);
    }
    std::pair<int, int> size{0, 0};
    if (const auto value = options.get("--size")) {
        size = parseSize(*value);
    }
    std::optional<double> bargeIn;
    if (const auto value = options.get("--barge-in-at")) {
        bargeIn = text::parseDecimal(*value);
        if (!bargeIn) {
            throw InputError("--barge-in-at: expected milliseconds, found '" + *value + "'");
        }
    }

    const PhoneticTables tables = loadTables(options);
    Utterance u;
    if (recorded) {
        u = tts::loadRecordedUtterance(*options.get("--audio"), readTranscription(options, in));
    } else {
        tts::EspeakSpeech speech(loadVoiceSettings(), warningsTo(err));
        u = speech.speak(textArgument(options, "say"));
    }
    const VisemeTrack track = buildVisemeTrack(u.phones, tables);
    std::ostringstream report;
    if (const auto wav = options.get("--wav")) {
        tts::writeWav(*wav, u.sampleRate, u.samples);
        report << *wav << ": " << text::formatMs(u.audioMs()) << " ms, " << u.sampleRate << " Hz, "
               << u.phones.phones.size() << " phones, " << u.words.size() << " words\n";
    }
    std::optional<ImageBase> base;
    if (options.has("--out") || options.has("--play")) {
        base = loadImageBase(options.get("--base").value_or(builtInPresenterOrThrow().string()),
                             tables);
    }
    if (const auto mp4 = options.get("--out")) {
        ExportOptions exportOptions;
        exportOptions.fps = fps;
        exportOptions.width = size.first;
        exportOptions.height = size.second;
        exportOptions.progress = progressBar(u.audioMs());
        const ExportReport r = exportVideo(u, track, *base, *mp4, exportOptions);
        report << *mp4 << ": " << r.frames << " frames at " << fps << " fps ("
               << text::formatMs(r.videoMs) << " ms of video, " << text::formatMs(r.audioMs)
               << " ms of audio)\n";
    }
    if (options.has("--play")) {
        AudioPlayer player(warningsTo(err));
        PlaybackOptions playback;
        playback.bargeInAtMs = bargeIn;
        const AvStats stats = playWithFace(u, track, *base, tables.restViseme(), player, playback);
        char line[320];
        if (stats.frames == 0) {
            std::snprintf(
                line, sizeof line,
                "A/V offset: no frame was shown while audio played (the audio device consumed "
                "%.0f ms of audio at once: it is not paced in real time)\n",
                u.audioMs());
        } else
            std::snprintf(
                line, sizeof line,
                "A/V offset (audio lag) over %d frames at %.0f Hz: mean %+.1f ms, worst %+.1f ms "
                "(range %+.1f .. %+.1f); ATSC IS-191 window -15/+45 ms: %s; clock: %s\n",
                stats.frames, playback.refreshHz, stats.meanLagMs, stats.worstLagMs, stats.minLagMs,
                stats.maxLagMs, stats.withinAtsc() ? "within" : "OUTSIDE",
                player.usingWallClock() ? "wall clock (no audio device)" : "audio device");
        report << line;
        if (bargeIn) {
            report << "barge-in at " << text::formatMs(*bargeIn) << " ms: audio stopped at "
                   << text::formatMs(player.stoppedAtMs()) << " ms\n";
        }
    }
    out << report.str();
    return 0;
}

int commandNormalize(const std::vector<std::string>& args, std::ostream& out) {
    const Options options(args, 1, {{"--text", true}}, 1);
    out << tts::normalize(textArgument(options, "normalize")).text << '\n';
    return 0;
}

}  // namespace rosto::app
