#pragma once

// The session as the customer saw and heard it (--record): the screen at the recording's frame
// rate, and the sound placed on the same timeline by the audio clock, so that the file keeps
// the sync the screen had.

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "rosto/synth/speech.hpp"
#include "rosto/video_export/video_export.hpp"

namespace rosto::kiosk {

class SessionRecording {
  public:
    SessionRecording(const std::filesystem::path& file, int screenWidth, int screenHeight,
                     int sampleRate);

    // Everything up to `t` (seconds since the start): the sound of `speaking` (played for the
    // `playing`-th time: a sentence repeated is the same utterance) while it is heard
    // (`heardMs`: the time into it heard at `t`), silence otherwise, and the screen, read with
    // `capture` (RGBA rows), for every frame that falls due.
    void advance(double t, const synth::Utterance* speaking, int playing,
                 std::optional<double> heardMs,
                 const std::function<void(std::vector<uint8_t>&)>& capture);
    video_export::ExportReport finish();

  private:
    int screenWidth_;
    video_export::ScreenRecorder recorder_;
    std::vector<uint8_t> screen_;
    std::vector<int16_t> sound_;
    long frames_ = 0;
    long samples_ = 0;
    int playing_ = -1;
    long utteranceStart_ = -1;  // its first sample, on the recording's timeline
};

}  // namespace rosto::kiosk
