// rosto demo: the main job until the kiosk exists. Speaks the greeting, shows its viseme track
// and, with --out DIR, writes what the kiosk would show: the audio, the frames, the video and the
// presenter's visemes.

#include <memory>
#include <sstream>
#include <system_error>

#include "commands.hpp"
#include "frames.hpp"
#include "rosto/cli/version.hpp"
#include "rosto/core/error.hpp"
#include "rosto/core/text.hpp"
#include "rosto/presenter/contact_sheet.hpp"
#include "rosto/tts_bridge/wav.hpp"
#include "rosto/video_export/video_export.hpp"
#include "track_format.hpp"

namespace rosto::cli {

void addDemoCommand(CLI::App& app, const Io& io) {
    struct Options {
        std::string out;
        bool force = false;
        std::string tables;
    };
    auto o = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "demo", "the main job: speak the greeting; with --out DIR also its audio, frames, video");
    command
        ->add_option("--out", o->out,
                     "write greeting.mp4, greeting.wav, frames/ and contact-sheet.png here "
                     "(a new or empty folder)")
        ->type_name("DIR");
    command->add_flag("--force", o->force, "write into a folder that is not empty");
    addTablesOption(*command, o->tables);
    command->callback([o, &io] {
        const std::string greeting = "Olá, bom dia! Em que posso ajudar?";
        const synth::Utterance utterance = makeSpeech(io, voiceOf("")).speak(greeting);
        const synth::PhoneticTables tables = loadTables(o->tables);
        const synth::VisemeTrack track = synth::buildVisemeTrack(utterance.phones, tables);
        std::ostringstream text;
        text << "Rosto " << kVersion << ": \"" << greeting
             << "\" spoken by eSpeak NG (pt-br): " << core::text::formatMs(utterance.audioMs())
             << " ms of audio, " << track.phones.size() << " phones, " << track.keys.size()
             << " key poses\n\n"
             << formatTrack(track, tables, true);
        if (!o->out.empty()) {
            const std::filesystem::path folder = o->out;
            std::error_code ec;
            if (std::filesystem::exists(folder, ec) && !std::filesystem::is_empty(folder, ec) &&
                !o->force) {
                throw core::InputError(
                    folder.string(), 0,
                    "demo: the folder is not empty; refusing to write into it (use --force)");
            }
            const synth::ImageBase base = loadBase("", tables);
            std::filesystem::create_directories(folder / "frames");
            tts_bridge::writeWav(folder / "greeting.wav", utterance.sampleRate, utterance.samples);
            presenter::writeContactSheet(base, tables, folder / "contact-sheet.png");
            const synth::HeadMotion head = synth::HeadMotion::of(utterance);
            const long count = writeFrames(track, base, 25, folder / "frames", &head);
            video_export::ExportOptions video;
            video.fps = 25;
            video_export::exportVideo(utterance, track, base, folder / "greeting.mp4", video);
            text << "\nwrote " << (folder / "greeting.mp4").string() << " (H.264 + AAC), "
                 << (folder / "greeting.wav").string() << ", " << count << " frames at 25 fps in "
                 << (folder / "frames").string() << " and "
                 << (folder / "contact-sheet.png").string() << "\n";
        }
        io.out << text.str();
    });
}

}  // namespace rosto::cli
