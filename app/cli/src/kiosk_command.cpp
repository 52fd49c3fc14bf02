// rosto kiosk: the attendant on the screen, running a dialogue script.

#include <memory>

#include "commands.hpp"
#include "rosto/core/error.hpp"
#include "rosto/core/log.hpp"
#include "rosto/dialogue/script.hpp"
#include "rosto/kiosk/kiosk.hpp"

namespace rosto::cli {

void addKioskCommand(CLI::App& app, const Io& io) {
    struct Options {
        std::string script;
        std::string base;
        std::string windowed;
        kiosk::KioskOptions kiosk;
        std::string screenshot;
        std::string tables;
    };
    auto o = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "kiosk", "the attendant on the screen, running a dialogue script (full screen)");
    command->footer(
        "Keys: 0-9 choose or type, F1-F8 the side keys, Enter confirms, Backspace clears, "
        "Escape goes back to the start. Without a display: SDL_VIDEODRIVER=offscreen or "
        "xvfb-run.");
    command->add_option("--script", o->script, "the dialogue script")
        ->type_name("FILE")
        ->required();
    command->add_option("--base", o->base, "image base folder (default: the built-in presenter)")
        ->type_name("DIR");
    command->add_option("--windowed", o->windowed, "a window of this size instead of full screen")
        ->type_name("WxH")
        ->check(videoSize());
    command->add_flag("--demo", o->kiosk.demo,
                      "play the script by itself, choosing options and typing fictional input");
    command->add_option("--run-for", o->kiosk.runForS, "stop after this many seconds")
        ->type_name("S")
        ->check(decimalBetween(0, 7 * 24 * 3600, "seconds, more than 0"));
    command->add_option("--screenshot", o->screenshot, "save the last frame as a PNG")
        ->type_name("FILE.png");
    command->add_flag("--stats", o->kiosk.stats,
                      "print frame times, late frames, memory and speech latency at the end");
    command->add_option("--hour", o->kiosk.hour, "the hour of the day, 0-23, for the greeting")
        ->check(CLI::Range(0, 23));
    addTablesOption(*command, o->tables);
    command->callback([o, &io] {
        if (!o->screenshot.empty()) {
            checkCanWrite(o->screenshot, true);  // a screenshot is made again and again
            o->kiosk.screenshot = o->screenshot;
        }
        if (!o->windowed.empty()) {
            std::tie(o->kiosk.width, o->kiosk.height) = parseVideoSize(o->windowed);
        }
        const auto script = loadScriptReporting(o->script, io.err);
        if (!script) {
            throw core::InputError(o->script + ": the script has errors; the kiosk does not start");
        }
        const synth::PhoneticTables tables = loadTables(o->tables);
        const std::string baseDir =
            o->base.empty() && script->presenter != "default" ? script->presenter : o->base;
        const synth::ImageBase base = loadBase(baseDir, tables);
        kiosk::KioskInputs inputs;
        inputs.script = &*script;
        inputs.base = &base;
        inputs.tables = &tables;
        inputs.warn = core::warningsTo(io.err);
        const synth::PresenterVoice voice = base.voice;
        inputs.makeSpeech = [&io, voice] {
            return std::make_unique<espeak::EspeakSpeech>(makeSpeech(io, voice));
        };
        kiosk::runKiosk(inputs, o->kiosk, io.out);
    });
}

}  // namespace rosto::cli
