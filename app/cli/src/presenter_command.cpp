// rosto make-presenter: draws the built-in presenter's image base (run by the build).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <future>
#include <memory>
#include <system_error>

#include "commands.hpp"
#include "data_paths.hpp"
#include "rosto/core/error.hpp"
#include "rosto/photo_builder/face_proportions.hpp"
#include "rosto/presenter/fidelity.hpp"
#include "rosto/presenter/presenter.hpp"

namespace rosto::cli {

namespace {

// What dlib finds on the presenter: its proportions against an adult's on the rest face and the
// eyes-closed face, one line a ratio, then whether every picture is one frontal face.
void printProportions(const synth::ImageBase& base, std::ostream& out) {
    const photo_builder::LandmarkDetector detector;
    const photo_builder::BaseFaces faces = photo_builder::facesOf(base);
    std::vector<const synth::RgbaImage*> pictures = {&faces.rest, &faces.eyesClosed};
    for (const auto& v : faces.visemes) {
        pictures.push_back(&v);
    }
    // dlib takes about a second a picture: two at a time
    std::vector<photo_builder::FaceReading> readings(pictures.size());
    const auto readFrom = [&](size_t first) {
        for (size_t i = first; i < pictures.size(); i += 2) {
            readings[i] = photo_builder::readFace(detector, *pictures[i]);
        }
    };
    auto other = std::async(std::launch::async, readFrom, 1);
    readFrom(0);
    other.get();
    const auto& rest = readings[0];
    const auto& closed = readings[1];
    if (rest.faces == 0) {
        out << "dlib finds no face on the rest face: no proportions to give\n";
    }
    out << "proportions by dlib's 68 landmarks on the rest face [on the eyes-closed face]; the "
           "adult range: from the canons' value to the photos', 10 % either side:\n";
    for (size_t i = 0; i < rest.proportions.size(); ++i) {
        const auto& p = rest.proportions[i];
        out << "  " << photo_builder::proportionLine(p);
        if (i < closed.proportions.size()) {
            char c[48];
            std::snprintf(c, sizeof c, " [%.2f]", closed.proportions[i].value);
            out << c;
        }
        out << (p.withinAdultRange(0.10) ? "" : "  OUTSIDE the adult range") << '\n';
    }
    size_t frontal = 0;
    double worstYaw = 0, worstRoll = 0;
    for (const auto& r : readings) {
        frontal += r.faces == 1 && r.pose.frontal(5) ? 1 : 0;
        worstYaw = std::max(worstYaw, std::abs(r.pose.yawDegrees));
        worstRoll = std::max(worstRoll, std::abs(r.pose.rollDegrees));
    }
    char line[160];
    std::snprintf(line, sizeof line,
                  "one frontal face (yaw and roll <= 5 degrees) on %zu of %zu pictures (rest, "
                  "eyes closed, %zu visemes); worst yaw %.1f, roll %.1f degrees\n",
                  frontal, readings.size(), faces.visemes.size(), worstYaw, worstRoll);
    out << line;
}

}  // namespace

void addMakePresenterCommand(CLI::App& app, const Io& io) {
    struct Options {
        std::string out;
        std::string fidelity;
        std::string postures;
        std::string tables;
        double scale = 1;
        bool proportions = false;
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
    command->add_flag("--proportions", o->proportions,
                      "instead: print the face's proportions against an adult's (dlib's 68 "
                      "landmarks on the rest and eyes-closed faces, one line a ratio) and whether "
                      "every viseme is one frontal face");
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
        if ((o->out.empty() ? 0 : 1) + (o->fidelity.empty() ? 0 : 1) + (o->proportions ? 1 : 0) !=
            1) {
            throw core::InputError(
                "make-presenter: give --out DIR (draw the base), --fidelity SHEET.png or "
                "--proportions (measure it), one of the three");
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
        if (o->proportions) {
            return printProportions(base, io.out);
        }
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
