#pragma once

// A spoken utterance and its face as a video file: H.264 (yuv420p) + AAC in MP4, faststart, so
// ordinary players and browsers play it. Uses FFmpeg's libraries.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>

#include "rosto/synth/expression.hpp"
#include "rosto/synth/image_base.hpp"
#include "rosto/synth/speech.hpp"
#include "rosto/synth/viseme_track.hpp"

namespace rosto::video_export {

struct ExportOptions {
    int fps = 25;
    int width = 0;   // 0: the face's size (rounded down to even numbers, as yuv420p needs)
    int height = 0;  // a different aspect ratio is letterboxed on the face's background colour
    // The head's motion with the speech (synth::HeadMotion's amplitude): 1 as the kiosk moves
    // it, 0 a still head (every frame as the renderer draws it).
    double headMotion = 1;
    // The face's expression through the whole video (neutral: the frames as rendered).
    synth::Expression expression;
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

// What a screen shows, with its sound, as it happens: frames at a constant rate and the audio
// that goes with them, written as they come (the kiosk's --record). The picture is scaled so
// that its longer side is at most `maxSide` pixels. Written to a temporary beside `out`, put in
// place by finish(); a recorder destroyed unfinished leaves nothing behind.
class ScreenRecorder {
  public:
    ScreenRecorder(const std::filesystem::path& out, int screenWidth, int screenHeight,
                   int sampleRate, int fps = 25, int maxSide = 1280);
    ~ScreenRecorder();
    ScreenRecorder(const ScreenRecorder&) = delete;
    ScreenRecorder& operator=(const ScreenRecorder&) = delete;

    int fps() const;
    int sampleRate() const;
    // The next frame: the screen's RGBA pixels, rows `stride` bytes apart.
    void addFrame(const uint8_t* rgba, int stride);
    // The next `count` samples of sound (mono int16 at sampleRate()).
    void addAudio(const int16_t* samples, size_t count);
    // Flushes the encoders and puts the file in place.
    ExportReport finish();

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace rosto::video_export
