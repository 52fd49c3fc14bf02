// rosto capture-guide: the photo session's guide, as text or a printable page.

#include <memory>

#include "commands.hpp"
#include "data_paths.hpp"
#include "rosto/core/file_io.hpp"
#include "rosto/photo_builder/capture_guide.hpp"

namespace rosto::cli {

void addCaptureGuideCommand(CLI::App& app, const Io& io) {
    struct Options {
        std::string html;
        std::string tables;
    };
    auto o = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "capture-guide",
        "the photo session's guide: the 34 visemes, what to say and hold, how to shoot");
    command
        ->add_option("--html", o->html,
                     "write a printable page, with the built-in presenter's mouth as the example")
        ->type_name("FILE");
    addTablesOption(*command, o->tables);
    command->callback([o, &io] {
        const synth::PhoneticTables tables = loadTables(o->tables);
        const auto steps = photo_builder::captureGuide(
            tables, requireConfigDir() / "presenter" / "capture-words.tsv");
        if (o->html.empty()) {
            io.out << photo_builder::captureGuideText(steps);
            return;
        }
        checkCanWrite(o->html, true);
        const synth::ImageBase example = loadBase("", tables);
        core::writeFileAtomically(o->html, photo_builder::captureGuideHtml(steps, example));
        io.out << "capture guide written to " << o->html << '\n';
    });
}

}  // namespace rosto::cli
