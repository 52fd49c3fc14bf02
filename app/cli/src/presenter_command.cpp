// rosto make-presenter: draws the built-in presenter's image base (run by the build).

#include <memory>
#include <system_error>

#include "commands.hpp"
#include "data_paths.hpp"
#include "rosto/core/error.hpp"
#include "rosto/presenter/fidelity.hpp"
#include "rosto/presenter/presenter.hpp"

namespace rosto::cli {

void addMakePresenterCommand(CLI::App& app, const Io& io) {
    struct Options {
        std::string out;
        std::string fidelity;
        std::string postures;
        std::string tables;
        double scale = 1;
    };
    auto o = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "make-presenter", "draw the built-in presenter's image base into a folder");
    command->add_option("--out", o->out, "a new or empty folder for the image base")
        ->type_name("DIR");
    command
        ->add_option("--fidelity", o->fidelity,
                     "instead: measure the in-between frames against the true in-between posture "
                     "(every ordered pair of visemes at s = 0.25, 0.5, 0.75), print the figures "
                     "and write the worst pairs to this PNG")
        ->type_name("SHEET.png");
    command
        ->add_option("--postures", o->postures,
                     "the posture table to draw (default: the data folder's "
                     "presenter/postures.txt)")
        ->type_name("FILE");
    command
        ->add_option("--scale", o->scale,
                     "size relative to the 600x800 design (the kiosk draws it at the size shown)")
        ->check(CLI::Range(0.25, 4.0));
    addTablesOption(*command, o->tables);
    command->callback([o, &io] {
        if (o->out.empty() == o->fidelity.empty()) {
            throw core::InputError(
                "make-presenter: give --out DIR (draw the base) or --fidelity "
                "SHEET.png (measure it), one of the two");
        }
        const std::filesystem::path dir = o->out;
        std::error_code ec;
        if (!dir.empty() && std::filesystem::exists(dir, ec) &&
            !std::filesystem::is_empty(dir, ec)) {
            throw core::InputError(dir.string(), 0,
                                   "make-presenter: the folder is not empty; refusing to "
                                   "overwrite it");
        }
        if (!o->fidelity.empty()) {
            checkCanWrite(o->fidelity, false);
        }
        const synth::PhoneticTables tables = loadTables(o->tables);
        const auto postures =
            presenter::loadPostures(o->postures.empty() ? requireConfigDir() / kPosturesRelativePath
                                                        : std::filesystem::path(o->postures),
                                    tables);
        const presenter::PresenterSize size{o->scale};
        const synth::ImageBase base = presenter::makePresenter(tables, postures, size);
        if (!o->fidelity.empty()) {
            const auto report =
                presenter::measureFidelity(tables, postures, base, size, {0.25, 0.5, 0.75});
            io.out << presenter::fidelityLine(report, tables) << '\n';
            presenter::writeFidelitySheet(report, tables, postures, base, size, o->fidelity);
            io.out << "worst pairs written to " << o->fidelity << '\n';
            return;
        }
        synth::saveImageBase(base, tables, dir);
        io.out << "presenter written to " << dir.string() << " (" << tables.visemes().size()
               << " visemes, " << base.face.width << "x" << base.face.height << " face)\n";
    });
}

}  // namespace rosto::cli
