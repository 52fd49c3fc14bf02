// rosto make-presenter: draws the built-in presenter's image base (run by the build).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <future>
#include <memory>
#include <system_error>

#include <unistd.h>

#include "commands.hpp"
#include "data_paths.hpp"
#include "rosto/core/error.hpp"
#include "rosto/photo_builder/face_proportions.hpp"
#include "rosto/photo_builder/one_photo_truth.hpp"
#include "rosto/presenter/fidelity.hpp"
#include "rosto/presenter/presenter.hpp"
#include "rosto/synth/png_io.hpp"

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
        frontal += r.faces == 1 && r.pose.frontal(photo_builder::kFrontalDrawingDegrees) ? 1 : 0;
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

// The one-portrait builder against the drawing: the presenter's rest face alone built into a
// base, each made viseme compared with the drawn one; the worst four into `sheet`.
void printOnePhoto(const synth::PhoneticTables& tables, const std::filesystem::path& postures,
                   const std::filesystem::path& sheet, std::ostream& out) {
    const photo_builder::LandmarkDetector detector;
    const auto work =
        std::filesystem::temp_directory_path() / ("rosto-one-photo-" + std::to_string(::getpid()));
    std::error_code ec;
    std::filesystem::remove_all(work, ec);
    // the method with the drawing's own lips, then the whole pipeline with dlib's
    photo_builder::OnePhotoFigures f, withDlib;
    try {
        f = photo_builder::measureOnePhoto(postures, tables, detector, work / "drawn", true);
        withDlib = photo_builder::measureOnePhoto(postures, tables, detector, work / "dlib", false);
    } catch (...) {
        std::filesystem::remove_all(work, ec);
        throw;
    }
    std::filesystem::remove_all(work, ec);
    for (const auto& v : f.visemes) {
        char line[96];
        std::snprintf(line, sizeof line, "  %-3s psnr %5.1f dB, contour %.2f px\n", v.name.c_str(),
                      v.psnrDb, v.contourPx);
        out << line;
    }
    synth::writePng(sheet, f.sheet);
    char rest[160];
    std::snprintf(rest, sizeof rest,
                  "the rest face's lip points against the drawing: %.2f px (the drawing's own), "
                  "%.2f px (dlib's)\n",
                  f.restContourPx, withDlib.restContourPx);
    out << rest << photo_builder::onePhotoLine(f) << "  (the drawing's lip points)\n"
        << photo_builder::onePhotoLine(withDlib) << "  (dlib's points)\n"
        << "worst visemes in " << sheet.string() << " (made | drawn | difference x4):";
    for (const auto& row : f.sheetRows) {
        out << "  " << row;
    }
    out << '\n';
}

struct MakePresenterOptions {
    std::string out;
    std::string fidelity;
    std::string onePhoto;
    std::string postures;
    std::string tables;
    double scale = 1;
    bool proportions = false;
};

void runMakePresenter(const MakePresenterOptions& o, const Io& io) {
    if ((o.out.empty() ? 0 : 1) + (o.fidelity.empty() ? 0 : 1) + (o.proportions ? 1 : 0) +
            (o.onePhoto.empty() ? 0 : 1) !=
        1) {
        throw core::InputError(
            "make-presenter: give --out DIR (draw the base), --fidelity SHEET.png, "
            "--proportions or --one-photo SHEET.png (measure it), one of the four");
    }
    if (!o.onePhoto.empty()) {
        checkCanWrite(o.onePhoto, false);
        return printOnePhoto(loadTables(o.tables),
                             o.postures.empty() ? requireConfigDir() / kPosturesRelativePath
                                                : std::filesystem::path(o.postures),
                             o.onePhoto, io.out);
    }
    const std::filesystem::path dir = o.out;
    std::error_code ec;
    if (!dir.empty() && std::filesystem::exists(dir, ec) && !std::filesystem::is_empty(dir, ec)) {
        throw core::InputError(dir.string(), 0,
                               "make-presenter: the folder is not empty; refusing to "
                               "overwrite it");
    }
    if (!o.fidelity.empty()) {
        checkCanWrite(o.fidelity, false);
    }
    const synth::PhoneticTables tables = loadTables(o.tables);
    const auto postures =
        presenter::loadPostures(o.postures.empty() ? requireConfigDir() / kPosturesRelativePath
                                                   : std::filesystem::path(o.postures),
                                tables);
    const presenter::PresenterSize size{o.scale};
    const synth::ImageBase base = presenter::makePresenter(tables, postures, size);
    if (o.proportions) {
        return printProportions(base, io.out);
    }
    if (!o.fidelity.empty()) {
        const auto report =
            presenter::measureFidelity(tables, postures, base, size, {0.25, 0.5, 0.75});
        io.out << presenter::fidelityLine(report, tables) << '\n';
        presenter::writeFidelitySheet(report, tables, postures, base, size, o.fidelity);
        io.out << "worst pairs written to " << o.fidelity << '\n';
        return;
    }
    synth::saveImageBase(base, tables, dir);
    io.out << "presenter written to " << dir.string() << " (" << tables.visemes().size()
           << " visemes, " << base.face.width << "x" << base.face.height << " face)\n";
}

}  // namespace

void addMakePresenterCommand(CLI::App& app, const Io& io) {
    auto o = std::make_shared<MakePresenterOptions>();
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
        ->add_option("--one-photo", o->onePhoto,
                     "instead: build a base from the presenter's rest face alone, as from a "
                     "portrait (build-base --portrait), compare each made viseme with the drawn "
                     "one (PSNR in the mask, lip contour distance), print the figures and write "
                     "the worst four to this PNG")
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
    command->callback([o, &io] { runMakePresenter(*o, io); });
}

}  // namespace rosto::cli
