#pragma once

// A spoken utterance and its face as a video file: H.264 (yuv420p) + AAC in MP4, faststart, so
// ordinary players and browsers play it. Uses FFmpeg's libraries.

#include <filesystem>
#include <functional>

#include "rosto/synth/image_base.hpp"
#include "rosto/synth/speech.hpp"
#include "rosto/synth/viseme_track.hpp"

namespace rosto::video_export {

struct ExportOptions {
    int fps = 25;
    int width = 0;   // 0: the face's size (rounded down to even numbers, as yuv420p needs)
    int height = 0;  // a different aspect ratio is letterboxed on the face's background colour
    std::function<void(double done)> progress;  // 0..1, called once per frame
};

struct ExportReport {
    long frames = 0;
    double videoMs = 0;
    double audioMs = 0;
};

// Writes to a temporary file beside `out` and renames it at the end: a failed export leaves
// nothing half-written. Throws std::runtime_error on encoder or I/O failure.
ExportReport exportVideo(const synth::Utterance& utterance, const synth::VisemeTrack& track,
                         const synth::ImageBase& base, const std::filesystem::path& out,
                         const ExportOptions& options);

}  // namespace rosto::video_export
