// rosto visemes: the context-dependent viseme track of a timed transcription.

#include <memory>

#include "commands.hpp"
#include "track_format.hpp"

namespace rosto::cli {

void addVisemesCommand(CLI::App& app, const Io& io) {
    struct Options {
        TranscriptionOptions input;
        bool explain = false;
        std::string tables;
    };
    auto o = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "visemes", "print the context-dependent viseme track of a timed transcription");
    command->footer(
        "Output: a header, then one tab-separated row per phone: start_ms, duration_ms, phone, "
        "viseme (its name without angle brackets) and image (its canonical index 1-34); "
        "--explain adds left, right and rule.");
    o->input.addTo(*command, true);
    command->add_flag("--explain", o->explain,
                      "add the context that decided each viseme: left, right and the rule");
    addTablesOption(*command, o->tables);
    command->callback([o, &io] {
        const synth::Transcription transcription = o->input.read(io);
        const synth::PhoneticTables tables = loadTables(o->tables);
        io.out << formatTrack(synth::buildVisemeTrack(transcription, tables), tables, o->explain);
    });
}

}  // namespace rosto::cli
