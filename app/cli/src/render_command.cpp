// rosto render: the frames of a transcription from an image base, and/or a contact sheet.

#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>
#include <system_error>

#include "commands.hpp"
#include "frames.hpp"
#include "rosto/core/error.hpp"
#include "rosto/core/text.hpp"
#include "rosto/presenter/contact_sheet.hpp"
#include "rosto/synth/gaze.hpp"
#include "rosto/synth/png_io.hpp"
#include "rosto/synth/renderer.hpp"

namespace rosto::cli {

namespace fs = std::filesystem;

namespace {

// OUTDIR must be new or empty, or --force; existing files are only ever replaced frame by frame.
void prepareFramesDir(const fs::path& dir, bool force) {
    std::error_code ec;
    if (fs::exists(dir, ec)) {
        if (!fs::is_directory(dir, ec)) {
            throw core::InputError(dir.string(), 0, "--frames: exists and is not a folder");
        }
        if (!fs::is_empty(dir, ec) && !force) {
            throw core::InputError(
                dir.string(), 0,
                "--frames: folder is not empty; refusing to write into it (use --force to replace "
                "frame_NNNNN.png files; nothing else is touched)");
        }
        return;
    }
    fs::create_directories(dir, ec);
    if (ec) {
        throw core::InputError(dir.string(), 0,
                               "--frames: cannot create the folder (" + ec.message() + ")");
    }
}

}  // namespace

long writeFrames(const synth::VisemeTrack& track, const synth::ImageBase& base, double fps,
                 const fs::path& dir, const synth::HeadMotion* head) {
    const long count = synth::frameCount(track.endMs - track.startMs, fps);
    synth::Renderer renderer(base);
    const synth::HeadFrame headFrame = synth::headFrameOf(base);
    // the eyes move with the head: on the customer, as in the kiosk and the export
    const synth::EyeMap eyes = head != nullptr ? synth::EyeMap::of(base) : synth::EyeMap{};
    synth::GazePath gaze;
    synth::RgbaImage frame, moved;
    for (long i = 0; i < count; ++i) {
        const double ms = track.startMs + static_cast<double>(i) * 1000 / fps;
        renderer.renderFrame(synth::poseAt(track, base, ms), frame);
        if (head != nullptr) {
            eyes.turn(frame, gaze.at(ms / 1000));
            synth::moveHead(frame, head->at(ms), headFrame, moved);
        }
        char name[32];
        std::snprintf(name, sizeof name, "frame_%05ld.png", i);
        synth::writePng(dir / name, head != nullptr ? moved : frame, synth::PngCompression::Fast);
    }
    return count;
}

void addRenderCommand(CLI::App& app, const Io& io) {
    struct Options {
        TranscriptionOptions input;
        std::string base;
        double fps = 0;
        std::string frames;
        std::string contactSheet;
        bool force = false;
        bool stillHead = false;
        std::string tables;
    };
    auto o = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "render", "render the frames of a transcription from an image base, or a contact sheet");
    command->footer(
        "Writes OUTDIR/frame_00000.png... covering the whole track (ceil(duration x fps) "
        "frames, frame i at i/fps). Everything is read and validated before anything is "
        "written; a non-empty OUTDIR or an existing FILE.png is refused unless --force, and "
        "--force only replaces frame_NNNNN.png files.");
    o->input.addTo(*command, true);
    command->add_option("--base", o->base, "image base folder (default: the built-in presenter)")
        ->type_name("DIR");
    command->add_option("--fps", o->fps, "frames per second, 1 to 240")
        ->type_name("N")
        ->check(fpsRange());
    command->add_option("--frames", o->frames, "write the frames into this folder")
        ->type_name("OUTDIR");
    command
        ->add_option("--contact-sheet", o->contactSheet,
                     "write all 34 visemes of the base, labelled, as one PNG")
        ->type_name("FILE.png");
    command->add_flag("--force", o->force, "replace existing frames or sheet");
    addHeadMotionOption(*command, o->stillHead);
    addTablesOption(*command, o->tables);
    command->callback([o, &io] {
        const bool wantsFrames = o->input.given() > 0 || !o->frames.empty();
        if (!wantsFrames && o->contactSheet.empty()) {
            throw core::InputError(
                "render: give --phones/--textgrid FILE --fps N --frames OUTDIR, or "
                "--contact-sheet FILE.png");
        }
        if (wantsFrames) {
            if (o->frames.empty()) {
                throw core::InputError(
                    "render: --frames OUTDIR is required with --phones/--textgrid");
            }
            if (o->fps <= 0) {
                throw core::InputError("render: --fps N is required with --frames");
            }
        }
        if (!o->contactSheet.empty()) {
            checkCanWrite(o->contactSheet, o->force);
        }
        // Read and validate every input before writing anything.
        const synth::PhoneticTables tables = loadTables(o->tables);
        std::optional<synth::VisemeTrack> track;
        std::optional<synth::HeadMotion> head;
        if (wantsFrames) {
            const synth::Transcription phones = o->input.read(io, o->base);
            track = synth::buildVisemeTrack(phones, tables);
            // timed phones carry no punctuation: no question's tilt
            head.emplace(phones, false, o->stillHead ? 0.0 : 1.0);
        }
        const synth::ImageBase base = loadBase(o->base, tables);

        std::ostringstream report;
        if (!o->contactSheet.empty()) {
            presenter::writeContactSheet(base, tables, o->contactSheet);
            report << "contact sheet: " << o->contactSheet << "\n";
        }
        if (track) {
            const fs::path dir = o->frames;
            prepareFramesDir(dir, o->force);
            const double durationMs = track->endMs - track->startMs;
            const long count =
                writeFrames(*track, base, o->fps, dir, o->stillHead ? nullptr : &*head);
            report << count << " frames (" << core::text::formatMs(durationMs) << " ms at "
                   << core::text::formatMs(o->fps) << " fps) in " << dir.string() << "\n";
        }
        io.out << report.str();
    });
}

}  // namespace rosto::cli
