// rosto phones / say / normalize: the speech side of the command line.

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>
#include <tuple>

#include "commands.hpp"
#include "progress_bar.hpp"
#include "rosto/audio_output/portaudio_player.hpp"
#include "rosto/core/error.hpp"
#include "rosto/core/log.hpp"
#include "rosto/core/text.hpp"
#include "rosto/dialogue/mood.hpp"
#include "rosto/kiosk/kiosk.hpp"
#include "rosto/playback/playback.hpp"
#include "rosto/synth/viseme_track.hpp"
#include "rosto/tts_bridge/recorded_speech.hpp"
#include "rosto/tts_bridge/wav.hpp"
#include "rosto/video_export/video_export.hpp"
#include "track_format.hpp"

namespace rosto::cli {

namespace {

// The text of `rosto say "..."` / `rosto normalize "..."`, given as the argument or as --text.
CLI::Option* addTextArgument(CLI::App& command, std::string& text) {
    return command.add_option("text,--text", text, "the text, in Brazilian Portuguese")
        ->type_name("\"...\"");
}

std::string requireText(const CLI::Option* option, const std::string& text,
                        const std::string& command) {
    if (option->count() == 0) {
        throw core::InputError(command + ": give the text to say, e.g. rosto " + command +
                               " \"Bom dia!\"");
    }
    return text;
}

std::string avOffsetLine(const playback::AvStats& stats, const synth::Utterance& u,
                         const playback::PlaybackOptions& playback, bool wallClock) {
    char line[320];
    if (stats.frames == 0) {
        std::snprintf(line, sizeof line,
                      "A/V offset: no frame was shown while audio played (the audio device "
                      "consumed %.0f ms of audio at once: it is not paced in real time)\n",
                      u.audioMs());
    } else {
        std::snprintf(
            line, sizeof line,
            "A/V offset (audio lag) over %d frames at %.0f Hz: mean %+.1f ms, worst %+.1f ms "
            "(range %+.1f .. %+.1f); ATSC IS-191 window -15/+45 ms: %s; clock: %s\n",
            stats.frames, playback.refreshHz, stats.meanLagMs, stats.worstLagMs, stats.minLagMs,
            stats.maxLagMs, stats.withinAtsc() ? "within" : "OUTSIDE",
            wallClock ? "wall clock (no audio device)" : "audio device");
    }
    return line;
}

}  // namespace

void addPhonesCommand(CLI::App& app, const Io& io) {
    auto input = std::make_shared<TranscriptionOptions>();
    CLI::App* command = app.add_subcommand(
        "phones", "print the timed phones of a text spoken by eSpeak NG (plain format)");
    command->footer("The output is editable and accepted by --phones.");
    input->addTo(*command, true);
    command->callback([input, &io] { io.out << formatPlainPhones(input->read(io)); });
}

namespace {

struct SayOptions {
    std::string text;
    CLI::Option* textOption = nullptr;
    std::string wav;
    std::string out;
    bool play = false;
    bool force = false;
    bool stillHead = false;
    std::string mood;
    std::string base;
    int fps = 25;
    std::string size;
    std::string audio;
    TranscriptionOptions timing;
    std::optional<double> bargeInAt;
    std::string tables;
};

// What `say` was asked for fits together; nothing existing is overwritten without --force.
void checkSay(const SayOptions& o) {
    const bool recorded = !o.audio.empty();
    if (o.wav.empty() && o.out.empty() && !o.play) {
        throw core::InputError("say: give --wav OUT.wav, --out OUT.mp4 and/or --play");
    }
    if (recorded && o.timing.given() == 0) {
        throw core::InputError(
            "say: --audio WAV needs its timing: --phones FILE or --textgrid FILE");
    }
    if (!recorded && o.timing.given() > 0) {
        throw core::InputError("say: --phones/--textgrid go with --audio WAV (recorded speech)");
    }
    for (const std::string* file : {&o.wav, &o.out}) {
        if (!file->empty()) {
            checkCanWrite(*file, o.force);
        }
    }
}

void exportSay(const SayOptions& o, const Io& io, const synth::Utterance& u,
               const synth::VisemeTrack& track, const synth::ImageBase& base,
               std::ostream& report) {
    video_export::ExportOptions exportOptions;
    exportOptions.fps = o.fps;
    exportOptions.headMotion = o.stillHead ? 0 : 1;
    if (!o.mood.empty()) {
        exportOptions.expression = kiosk::expressionOf(*dialogue::moodNamed(o.mood));
    }
    if (!o.size.empty()) {
        std::tie(exportOptions.width, exportOptions.height) = parseVideoSize(o.size);
    }
    if (io.errIsTerminal) {
        exportOptions.progress = progressBar(io.err, u.audioMs());
    }
    const auto r = video_export::exportVideo(u, track, base, o.out, exportOptions);
    report << o.out << ": " << r.frames << " frames at " << o.fps << " fps ("
           << core::text::formatMs(r.videoMs) << " ms of video, " << core::text::formatMs(r.audioMs)
           << " ms of audio)\n";
}

void playSay(const SayOptions& o, const Io& io, const synth::Utterance& u,
             const synth::VisemeTrack& track, const synth::ImageBase& base,
             const synth::PhoneticTables& tables, std::ostream& report) {
    audio_output::PortAudioPlayer player(core::warningsTo(io.err));
    playback::PlaybackOptions playback;
    if (o.bargeInAt) {
        playback.bargeInAt = core::Millis(*o.bargeInAt);
    }
    const playback::AvStats stats =
        playback::playWithFace(u, track, base, tables.restViseme(), player, playback);
    report << avOffsetLine(stats, u, playback, player.usingWallClock());
    if (o.bargeInAt) {
        report << "barge-in at " << core::text::formatMs(*o.bargeInAt) << " ms: audio stopped at "
               << core::text::formatMs(player.stoppedAt().count()) << " ms\n";
    }
}

void runSay(const SayOptions& o, const Io& io) {
    checkSay(o);
    const bool recorded = !o.audio.empty();
    const synth::PhoneticTables tables = loadTables(o.tables);
    // The base (read before anything is written) also names the voice; without video or
    // playback only its manifest's voice is read.
    std::optional<synth::ImageBase> base;
    if (!o.out.empty() || o.play) {
        base = loadBase(o.base, tables);
    }
    const synth::Utterance u = recorded
                                   ? tts_bridge::loadRecordedUtterance(o.audio, o.timing.read(io))
                                   : makeSpeech(io, base ? base->voice : voiceOf(o.base))
                                         .speak(requireText(o.textOption, o.text, "say"));
    const synth::VisemeTrack track = synth::buildVisemeTrack(u.phones, tables);
    std::ostringstream report;
    if (!o.wav.empty()) {
        tts_bridge::writeWav(o.wav, u.sampleRate, u.samples);
        report << o.wav << ": " << core::text::formatMs(u.audioMs()) << " ms, " << u.sampleRate
               << " Hz, " << u.phones.phones.size() << " phones, " << u.words.size() << " words\n";
    }
    if (!o.out.empty()) {
        exportSay(o, io, u, track, *base, report);
    }
    if (o.play) {
        playSay(o, io, u, track, *base, tables, report);
    }
    io.out << report.str();
}

}  // namespace

void addSayCommand(CLI::App& app, const Io& io) {
    auto o = std::make_shared<SayOptions>();
    CLI::App* command = app.add_subcommand(
        "say", "speak a text: to a WAV, as an MP4 of the presenter, or played in sync");
    command->footer(
        "--play plays through PortAudio with the audio clock as the master and prints the A/V "
        "offset statistics; without a sound device it goes on against the wall clock. Existing "
        "files are never replaced without --force; a failed export leaves no partial file.");
    o->textOption = addTextArgument(*command, o->text);
    command->add_option("--wav", o->wav, "the speech as a 16-bit mono WAV")->type_name("OUT.wav");
    command->add_option("--out", o->out, "H.264 + AAC video of the presenter saying it")
        ->type_name("OUT.mp4");
    command->add_flag("--play", o->play,
                      "play it in sync (audio clock) and print the A/V offset statistics");
    command->add_flag("--force", o->force, "replace existing output files");
    addHeadMotionOption(*command, o->stillHead);
    command
        ->add_option(
            "--mood", o->mood,
            std::string("the face's expression in the video, as a script's node says it: ") +
                dialogue::moodNames() + " (default neutral)")
        ->type_name("MOOD")
        ->check([](const std::string& v) {
            return dialogue::moodNamed(v) ? std::string()
                                          : "expected " + std::string(dialogue::moodNames());
        });
    command->add_option("--base", o->base, "image base folder (default: the built-in presenter)")
        ->type_name("DIR");
    command->add_option("--fps", o->fps, "video frames per second, 1 to 240 (default 25)")
        ->type_name("N")
        ->check(fpsRange());
    command->add_option("--size", o->size, "video size, e.g. 1280x720 (default: the face's)")
        ->type_name("WxH")
        ->check(videoSize());
    command
        ->add_option("--audio", o->audio,
                     "recorded speech (16-bit PCM WAV) instead of eSpeak NG; needs its timing "
                     "with --phones or --textgrid")
        ->type_name("WAV");
    o->timing.addTo(*command, false);
    command
        ->add_option("--barge-in-at", o->bargeInAt,
                     "with --play: stop the speech there, as a touch on the screen would")
        ->type_name("MS")
        ->check(decimalWhere([](double v) { return v >= 0; }, "milliseconds"));
    addTablesOption(*command, o->tables);
    command->callback([o, &io] { runSay(*o, io); });
}

void addNormalizeCommand(CLI::App& app, const Io& io) {
    struct Options {
        std::string text;
        CLI::Option* textOption = nullptr;
    };
    auto o = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand("normalize",
                                           "print a text as it will be read (numbers, money, "
                                           "dates... in words)");
    o->textOption = addTextArgument(*command, o->text);
    command->callback([o, &io] {
        const std::string text = requireText(o->textOption, o->text, "normalize");
        io.out << loadNormalizer()->normalize(text).text << '\n';
    });
}

}  // namespace rosto::cli
