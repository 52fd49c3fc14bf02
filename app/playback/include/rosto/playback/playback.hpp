#pragma once

// Speech played with the face in sync, in a loop of its own: SpeechInSync stepped at every
// display refresh, each frame drawn for the refresh it will be shown at.

#include <functional>
#include <optional>

#include "rosto/core/clock.hpp"
#include "rosto/core/frame_rate.hpp"
#include "rosto/playback/audio_clock.hpp"
#include "rosto/playback/frame_sink.hpp"
#include "rosto/playback/speech_in_sync.hpp"

namespace rosto::playback {

struct PlaybackOptions {
    double refreshHz = core::kKioskRefreshHz;
    std::optional<core::Millis> bargeInAt;  // stop the speech there (a customer touched it)
    core::Millis restRamp{120};
};

// How the loop waits for a display refresh: `now` (seconds) and `sleepUntil` (an instant on
// now's clock). Both injectable, so a test runs a whole utterance on a fake clock.
struct Pacing {
    core::Clock now = core::steadySeconds;
    std::function<void(core::Seconds)> sleepUntil;  // empty: sleep on the real clock
};

// Plays `utterance` on `audio` and shows `track` until both are done. `sink` (if any) receives
// each frame (the mouth region, for a compositor) at the moment it goes on screen.
AvStats playWithFace(const synth::Utterance& utterance, const synth::VisemeTrack& track,
                     const synth::ImageBase& base, synth::VisemeId rest, AudioClock& audio,
                     const PlaybackOptions& options, FrameSink* sink = nullptr,
                     const Pacing& pacing = {});

}  // namespace rosto::playback
