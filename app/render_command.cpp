#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <system_error>

#include "cli_support.hpp"
#include "commands.hpp"
#include "rosto/synth/png_io.hpp"
#include "rosto/synth/renderer.hpp"
#include "rosto/synth/text.hpp"
#include "rosto/synth/viseme_track.hpp"

namespace rosto::app {

namespace fs = std::filesystem;

void checkCanWrite(const fs::path& file, bool force) {
    std::error_code ec;
    if (fs::is_directory(file, ec)) {
        throw InputError(file.string(), 0, "is a folder, expected a file name");
    }
    if (fs::exists(file, ec) && !force) {
        throw InputError(file.string(), 0,
                         "already exists; refusing to overwrite it (use --force)");
    }
}

namespace {

double parseFps(const std::string& value) {
    const auto fps = text::parseDecimal(value);
    if (!fps || *fps <= 0 || *fps > 1000) {
        throw InputError("--fps: expected frames per second as a number > 0 and <= 1000, found '" +
                         value + "'");
    }
    return *fps;
}

// OUTDIR must be new or empty, or --force; existing files are only ever replaced frame by frame.
void prepareFramesDir(const fs::path& dir, bool force) {
    std::error_code ec;
    if (fs::exists(dir, ec)) {
        if (!fs::is_directory(dir, ec)) {
            throw InputError(dir.string(), 0, "--frames: exists and is not a folder");
        }
        if (!fs::is_empty(dir, ec) && !force) {
            throw InputError(
                dir.string(), 0,
                "--frames: folder is not empty; refusing to write into it (use --force to replace "
                "frame_NNNNN.png files; nothing else is touched)");
        }
        return;
    }
    fs::create_directories(dir, ec);
    if (ec) {
        throw InputError(dir.string(), 0,
                         "--frames: cannot create the folder (" + ec.message() + ")");
    }
}

}  // namespace

long writeFrames(const VisemeTrack& track, const ImageBase& base, double fps, const fs::path& dir) {
    const long count = frameCount(track.endMs - track.startMs, fps);
    Renderer renderer(base);
    RgbaImage frame;
    for (long i = 0; i < count; ++i) {
        renderer.renderFrame(
            poseAt(track, base, track.startMs + static_cast<double>(i) * 1000 / fps), frame);
        char name[32];
        std::snprintf(name, sizeof name, "frame_%05ld.png", i);
        writePng(dir / name, frame, PngCompression::Fast);
    }
    return count;
}

int commandRender(const std::vector<std::string>& args, std::istream& in, std::ostream& out) {
    const Options options(args, 1,
                          {{"--phones", true},
                           {"--textgrid", true},
                           {"--text", true},
                           {"--base", true},
                           {"--fps", true},
                           {"--frames", true},
                           {"--contact-sheet", true},
                           {"--force", false},
                           {"--tables", true}});
    const bool force = options.has("--force");
    const bool wantsFrames =
        options.has("--phones") || options.has("--textgrid") || options.has("--frames");
    if (!wantsFrames && !options.has("--contact-sheet")) {
        throw InputError(
            "render: give --phones/--textgrid FILE --fps N --frames OUTDIR, or --contact-sheet "
            "FILE.png");
    }
    const std::string baseDir = options.get("--base").value_or(builtInPresenterOrThrow().string());
    double fps = 0;
    if (wantsFrames) {
        if (!options.has("--frames")) {
            throw InputError("render: --frames OUTDIR is required with --phones/--textgrid");
        }
        if (!options.has("--fps")) {
            throw InputError("render: --fps N is required with --frames");
        }
        fps = parseFps(*options.get("--fps"));
    }
    if (const auto sheet = options.get("--contact-sheet")) {
        checkCanWrite(*sheet, force);
    }

    // Read and validate every input before writing anything.
    const PhoneticTables tables = loadTables(options);
    std::optional<VisemeTrack> track;
    if (wantsFrames) {
        track = buildVisemeTrack(readTranscription(options, in), tables);
    }
    const ImageBase base = loadImageBase(baseDir, tables);

    std::ostringstream report;
    if (const auto sheet = options.get("--contact-sheet")) {
        writeContactSheet(base, tables, *sheet);
        report << "contact sheet: " << *sheet << "\n";
    }
    if (track) {
        const fs::path dir = *options.get("--frames");
        prepareFramesDir(dir, force);
        const double durationMs = track->endMs - track->startMs;
        const long count = writeFrames(*track, base, fps, dir);
        report << count << " frames (" << text::formatMs(durationMs) << " ms at "
               << text::formatMs(fps) << " fps) in " << dir.string() << "\n";
    }
    out << report.str();
    return 0;
}

}  // namespace rosto::app
