// rosto build-base: a photo session of a real person into an image base, with a report.

#include <ctime>
#include <memory>

#include "commands.hpp"
#include "data_paths.hpp"
#include "rosto/cli/version.hpp"
#include "rosto/core/error.hpp"
#include "rosto/core/text.hpp"
#include "rosto/photo_builder/base_builder.hpp"
#include "rosto/photo_builder/portrait.hpp"

namespace rosto::cli {

namespace {

std::string today() {
    const std::time_t now = std::time(nullptr);
    char text[16];
    std::tm tm{};
    gmtime_r(&now, &tm);
    std::strftime(text, sizeof text, "%Y-%m-%d", &tm);
    return text;
}

}  // namespace

namespace {

struct BuildBaseOptions {
    std::string photos;
    std::string portrait;
    std::string eyesClosed;
    std::string smile;
    std::string out;
    std::string name;
    std::string consent;
    std::string points;
    std::string model;
    std::string tables;
    std::string voice;
    int pitch = -1;
    bool force = false;
};

// The builder's options from the command line; `expected` (the built-in presenter's shapes)
// is what the mouth-shape check compares with.
photo_builder::BuildOptions buildOptions(const BuildBaseOptions& o,
                                         const synth::ImageBase& expected) {
    photo_builder::BuildOptions options;
    options.consent = o.consent;
    if (!o.points.empty()) {
        options.handPoints = photo_builder::readHandPoints(o.points);
    }
    if (!o.portrait.empty()) {
        const auto photo = std::filesystem::absolute(o.portrait).lexically_normal();
        options.name = !o.name.empty() ? o.name : photo.stem().string();
        options.source = "the portrait " + photo.string() +
                         ", built by rosto build-base --portrait " + std::string(kVersion) +
                         " on " + today();
    } else {
        const auto folder = std::filesystem::absolute(o.photos).lexically_normal();
        options.name = !o.name.empty() ? o.name
                                       : (folder.has_filename() ? folder.filename()
                                                                : folder.parent_path().filename())
                                             .string();
        options.source = "photos in " + folder.string() + ", built by rosto build-base " +
                         std::string(kVersion) + " on " + today();
    }
    options.expectedShapes = &expected;
    options.voice = {o.voice, o.voice.empty() ? -1 : o.pitch};
    options.landmarkModel =
        o.model.empty() ? photo_builder::kDefaultModel : std::filesystem::path(o.model);
    return options;
}

void runBuildBase(const BuildBaseOptions& o, const Io& io) {
    const synth::PhoneticTables tables = loadTables(o.tables);
    if (core::text::trim(o.consent).empty()) {
        throw core::InputError(
            "build-base: --consent is required: a real person's face is personal data "
            "(biometric data is sensitive under the LGPD). Say who agreed, when and for what "
            "use, e.g. --consent \"Maria Silva, 2026-12-01, atendente virtual dos terminais "
            "do Banco X\"");
    }
    if (!o.eyesClosed.empty() && o.portrait.empty()) {
        throw core::InputError(
            "build-base: --eyes-closed goes with --portrait (a session gives its own "
            "olhos-fechados.jpg)");
    }
    if (!o.smile.empty() && o.portrait.empty()) {
        throw core::InputError(
            "build-base: --smile goes with --portrait (a session gives its own sorriso.jpg)");
    }
    if (o.photos.empty() == o.portrait.empty()) {
        throw core::InputError(
            "build-base: give either PHOTOS_DIR (a photo session) or --portrait PHOTO (one "
            "portrait), not both");
    }
    photo_builder::checkOutputFolder(o.out, o.force);
    const synth::ImageBase expected = loadBase("", tables);
    const photo_builder::BuildOptions options = buildOptions(o, expected);
    const photo_builder::LandmarkDetector detector(options.landmarkModel);
    const photo_builder::BuildResult result = [&] {
        if (!o.portrait.empty()) {
            return photo_builder::buildFromPortrait(
                o.portrait, requireConfigDir() / kPosturesRelativePath, options, detector, tables,
                o.eyesClosed, o.smile);
        }
        const photo_builder::PhotoSession session = photo_builder::readSession(o.photos, tables);
        return photo_builder::buildBase(session, options, detector, tables);
    }();
    const std::string report = photo_builder::reportText(result.report);
    if (result.report.failed()) {
        io.err << report;
        const int errors = result.report.count(photo_builder::Severity::Error);
        throw core::InputError("build-base: not built (" + std::to_string(errors) +
                               (errors == 1 ? " error" : " errors") +
                               " in the report above); nothing was written");
    }
    photo_builder::writeBuild(result, tables, o.out, o.force);
    io.out << report << "\nimage base written to " << o.out << " (face " << result.base.face.width
           << "x" << result.base.face.height << ", mouth crop " << result.base.cropWidth() << "x"
           << result.base.cropHeight() << "); look at contact-sheet.png and report.html there\n";
}

}  // namespace

void addBuildBaseCommand(CLI::App& app, const Io& io) {
    auto o = std::make_shared<BuildBaseOptions>();
    CLI::App* command = app.add_subcommand(
        "build-base",
        "build an image base from a photo session of a real person, or from one portrait");
    command->footer(
        "PHOTOS_DIR holds base.jpg (the neutral face, mouth closed) and one photo per viseme: "
        "01.jpg-34.jpg or the visemes' names (p1.jpg, ʃ2.jpg…), JPEG or PNG, optionally "
        "olhos-fechados.jpg (the eyes shut, for blinking) and sorriso.jpg (a smile, lips "
        "closed, for the size of the presenter's smile), or a photos.txt "
        "saying which is which (rosto capture-guide says what to shoot). Or --portrait PHOTO: one "
        "frontal, neutral, closed-mouth portrait, from which every viseme and the blink are made "
        "(docs/photo-session.md, \"One portrait\"). The folder OUT gets the "
        "base (load it with --base), contact-sheet.png and report.txt / report.html. A build with "
        "errors writes nothing, prints the report and exits with status 2.");
    command->add_option("PHOTOS_DIR", o->photos, "the session's photos");
    command
        ->add_option("--portrait", o->portrait,
                     "instead of a session: one frontal, neutral, closed-mouth portrait of a "
                     "consenting person; the 34 visemes and the blink are made from it")
        ->type_name("PHOTO");
    command
        ->add_option("--eyes-closed", o->eyesClosed,
                     "with --portrait: a second photo of the same sitting, the eyes shut and "
                     "nothing else moved, for the blink (else the lids are made from the "
                     "portrait's)")
        ->type_name("PHOTO");
    command
        ->add_option("--smile", o->smile,
                     "with --portrait: a photo of the same sitting smiling, lips closed, for the "
                     "size of the presenter's smile (else an average face's)")
        ->type_name("PHOTO");
    command->add_option("--out", o->out, "the image base folder to create")
        ->type_name("DIR")
        ->required();
    command->add_option("--name", o->name, "the presenter's name (default: the folder's name)");
    command
        ->add_option("--consent", o->consent,
                     "who agreed to the use of their face, when, for what (required: LGPD)")
        ->type_name("TEXT");
    command
        ->add_option("--points", o->points,
                     "hand-marked landmarks for photos where detection fails (rosto landmarks' "
                     "format)")
        ->type_name("FILE");
    command->add_option("--model", o->model, "a dlib 68-point shape predictor")->type_name("FILE");
    command
        ->add_option("--voice", o->voice,
                     "the eSpeak NG variant of the pt-br voice that suits the face (f3, m2…)")
        ->type_name("VARIANT")
        ->check([](const std::string& v) {
            return synth::isVoiceVariantName(v) ? std::string()
                                                : "letters, digits, _ or -, at most 32";
        });
    command->add_option("--pitch", o->pitch, "the voice's base pitch, 0-100")
        ->check(CLI::Range(0, 100));
    command->add_flag("--force", o->force, "replace an existing image base in OUT");
    addTablesOption(*command, o->tables);
    command->callback([o, &io] { runBuildBase(*o, io); });
}

}  // namespace rosto::cli
