#include "cli.hpp"

#include <cmath>
#include <cstdio>
#include <exception>
#include <functional>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "cli_support.hpp"
#include "commands.hpp"
#include "config_paths.hpp"
#include "presenter.hpp"
#include "rosto/synth/error.hpp"
#include "rosto/synth/phonetic_tables.hpp"
#include "rosto/synth/png_io.hpp"
#include "rosto/synth/renderer.hpp"
#include "rosto/synth/text.hpp"
#include "rosto/synth/transcription.hpp"
#include "rosto/synth/viseme_track.hpp"
#include "rosto/tts/wav.hpp"
#include "video_export.hpp"

namespace rosto::app {

namespace {

constexpr const char* kVersion = "0.1.0";

const char* kUsage =
    "Usage: rosto COMMAND [OPTIONS]\n"
    "\n"
    "Commands:\n"
    "  demo      the main job: speak the greeting; with --out DIR also its audio, frames, visemes\n"
    "  visemes   print the context-dependent viseme track of a timed transcription\n"
    "  phones    print the timed phones of a text spoken by eSpeak NG (plain format)\n"
    "  say       speak a text: to a WAV, as an MP4 of the presenter, or played in sync\n"
    "  normalize print a text as it will be read (numbers, money, dates... in words)\n"
    "  make-presenter  draw the built-in presenter's image base into a folder\n"
    "  render    render the frames of a transcription from an image base, or a contact sheet\n"
    "  help      show this text\n"
    "  version   print the version\n"
    "\n"
    "rosto visemes (--phones FILE | --textgrid FILE | --text \"...\") [--explain] [--tables FILE]\n"
    "  --phones FILE    plain format: one 'PHONE DURATION_MS' per line ('-' reads stdin)\n"
    "  --textgrid FILE  Praat TextGrid; tier 'phones' or 'phone', else the first interval tier\n"
    "  --explain        add the context used: left, right and the rule that decided\n"
    "  --tables FILE    phonetic tables to use instead of config/phonetics/pt-br.visemes\n"
    "  --text \"...\"     speak the text with eSpeak NG (pt-br) and use its phones\n"
    "  Output: tab-separated start_ms, duration_ms, phone, viseme, image (canonical 1-34).\n"
    "\n"
    "rosto phones --text \"...\"              timed phones, editable and accepted by --phones\n"
    "rosto say \"...\" [--wav OUT.wav] [--out OUT.mp4] [--play] [--force]\n"
    "  --wav OUT.wav      the speech, 16-bit mono WAV\n"
    "  --out OUT.mp4      H.264 + AAC video of the presenter saying it [--base DIR] [--fps 25|30]\n"
    "                     [--size WxH]; recorded speech: --audio WAV with --phones/--textgrid "
    "FILE\n"
    "  --play             play it in sync (audio clock) and print the A/V offset statistics;\n"
    "                     --barge-in-at MS stops the speech there, as a touch on the screen would\n"
    "rosto normalize \"...\"                  the text as it will be read\n"
    "\n"
    "rosto render (--phones FILE | --textgrid FILE | --text \"...\") [--base DIR] --fps N\n"
    "             --frames OUTDIR [--force]\n"
    "rosto render [--base DIR] --contact-sheet FILE.png [--force]\n"
    "  writes OUTDIR/frame_00000.png... covering the whole track (ceil(duration x fps) frames);\n"
    "  a non-empty OUTDIR or an existing FILE.png is refused unless --force.\n"
    "\n"
    "Exit status: 0 success, 2 bad arguments or input (message names file:line), 1 other "
    "failure.\n";

std::string neighbourGroup(const VisemeTrack& track, const PhoneticTables& tables, long index) {
    if (index < 0 || index >= static_cast<long>(track.phones.size())) {
        return "#";
    }
    return tables.groupOf(track.phones[static_cast<size_t>(index)].phone).representative;
}

std::string formatTrack(const VisemeTrack& track, const PhoneticTables& tables, bool explain) {
    std::ostringstream text;
    text << "start_ms\tduration_ms\tphone\tviseme\timage";
    if (explain) {
        text << "\tleft\tright\trule";
    }
    text << '\n';
    for (size_t i = 0; i < track.phones.size(); ++i) {
        const auto& pv = track.phones[i];
        const auto& viseme = tables.visemes()[pv.viseme];
        text << text::formatMs(pv.timed.startMs) << '\t' << text::formatMs(pv.timed.durationMs)
             << '\t' << tables.phones()[pv.phone].symbol << '\t' << viseme.name << '\t'
             << viseme.index;
        if (explain) {
            const auto kind = tables.groupOf(pv.phone).kind;
            std::string left = "-";
            std::string right = "-";
            if (kind == SegmentKind::Consonant) {
                left = contextClassLetter(pv.context.left);
                right = contextClassLetter(pv.context.right);
            } else if (kind == SegmentKind::Vowel) {
                left = neighbourGroup(track, tables, static_cast<long>(i) - 1);
                right = neighbourGroup(track, tables, static_cast<long>(i) + 1);
            }
            text << '\t' << left << '\t' << right << '\t' << contextRuleName(pv.context.rule);
        }
        text << '\n';
    }
    return text.str();
}

int commandVisemes(const std::vector<std::string>& args, std::istream& in, std::ostream& out) {
    const Options options(args, 1,
                          {{"--phones", true},
                           {"--textgrid", true},
                           {"--text", true},
                           {"--explain", false},
                           {"--tables", true}});
    const Transcription transcription = readTranscription(options, in);
    const PhoneticTables tables = loadTables(options);
    out << formatTrack(buildVisemeTrack(transcription, tables), tables, options.has("--explain"));
    return kExitOk;
}

// Until the kiosk exists, the main job speaks the greeting, shows its viseme track and, with
// --out DIR, writes what the kiosk would show: the audio, the frames and the presenter's visemes.
int commandDemo(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    const Options options(args, 1, {{"--tables", true}, {"--out", true}, {"--force", false}});
    const std::string greeting = "Olá, bom dia! Em que posso ajudar?";
    tts::EspeakSpeech speech(loadVoiceSettings(), warningsTo(err));
    const Utterance utterance = speech.speak(greeting);
    const PhoneticTables tables = loadTables(options);
    const VisemeTrack track = buildVisemeTrack(utterance.phones, tables);
    std::ostringstream text;
    text << "Rosto " << kVersion << ": \"" << greeting
         << "\" spoken by eSpeak NG (pt-br): " << text::formatMs(utterance.audioMs())
         << " ms of audio, " << track.phones.size() << " phones, " << track.keys.size()
         << " key poses\n\n"
         << formatTrack(track, tables, true);
    if (const auto dir = options.get("--out")) {
        const std::filesystem::path folder = *dir;
        std::error_code ec;
        if (std::filesystem::exists(folder, ec) && !std::filesystem::is_empty(folder, ec) &&
            !options.has("--force")) {
            throw InputError(
                folder.string(), 0,
                "demo: the folder is not empty; refusing to write into it (use --force)");
        }
        std::filesystem::create_directories(folder / "frames");
        const ImageBase base = loadImageBase(builtInPresenterOrThrow(), tables);
        tts::writeWav(folder / "greeting.wav", utterance.sampleRate, utterance.samples);
        writeContactSheet(base, tables, folder / "contact-sheet.png");
        const long count = writeFrames(track, base, 25, folder / "frames");
        ExportOptions video;
        video.fps = 25;
        exportVideo(utterance, track, base, folder / "greeting.mp4", video);
        text << "\nwrote " << (folder / "greeting.mp4").string() << " (H.264 + AAC), "
             << (folder / "greeting.wav").string() << ", " << count << " frames at 25 fps in "
             << (folder / "frames").string() << " and " << (folder / "contact-sheet.png").string()
             << "\n";
    }
    out << text.str();
    return kExitOk;
}

}  // namespace

int runCli(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
           std::ostream& err) {
    try {
        if (args.empty() || args[0] == "help" || args[0] == "--help" || args[0] == "-h") {
            (args.empty() ? err : out) << kUsage;
            return args.empty() ? kExitBadInput : kExitOk;
        }
        const std::string& command = args[0];
        if (command == "version" || command == "--version") {
            out << "rosto " << kVersion << '\n';
            return kExitOk;
        }
        if (command == "demo") {
            return commandDemo(args, out, err);
        }
        if (command == "phones") {
            return commandPhones(args, in, out);
        }
        if (command == "say") {
            return commandSay(args, in, out, err);
        }
        if (command == "normalize") {
            return commandNormalize(args, out);
        }
        if (command == "make-presenter") {
            return commandMakePresenter(args, out);
        }
        if (command == "render") {
            return commandRender(args, in, out);
        }
        if (command == "visemes") {
            return commandVisemes(args, in, out);
        }
        throw InputError("unknown command '" + command + "' (see 'rosto help')");
    } catch (const InputError& e) {
        err << "rosto: " << e.what() << '\n';
        return kExitBadInput;
    } catch (const std::exception& e) {
        err << "rosto: error: " << e.what() << '\n';
        return kExitFailure;
    }
}

}  // namespace rosto::app
