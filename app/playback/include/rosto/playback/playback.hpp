#pragma once

// Speech played with the face in sync: the audio clock is the master; each frame is rendered for
// the moment it will be on screen (the next display refresh) and, at that moment, its time is
// compared with the audio time being heard.

#include <functional>
#include <optional>

#include "rosto/core/clock.hpp"
#include "rosto/playback/audio_clock.hpp"
#include "rosto/playback/frame_sink.hpp"
#include "rosto/synth/image_base.hpp"
#include "rosto/synth/renderer.hpp"
#include "rosto/synth/viseme_track.hpp"

namespace rosto::playback {

// Audio lag per frame: the frame's time minus the audio time heard when it is shown. ATSC IS-191
// allows audio at most 15 ms early (lag -15) and 45 ms late (lag +45).
struct AvStats {
    int frames = 0;
    double meanLagMs = 0;
    double worstLagMs = 0;  // largest in magnitude, with its sign
    double minLagMs = 0;
    double maxLagMs = 0;
    bool withinAtsc() const { return frames > 0 && minLagMs >= -15 && maxLagMs <= 45; }
    void add(double lagMs);
};

struct PlaybackOptions {
    double refreshHz = 60;
    std::optional<double> bargeInAtMs;  // stop the speech there (a customer touched the screen)
    double restRampMs = 120;
};

// How the loop waits for a display refresh: `now` (seconds) and `sleepUntil` (an instant on
// now's clock). Both injectable, so a test runs a whole utterance on a fake clock.
struct Pacing {
    core::Clock now = core::steadySeconds;
    std::function<void(double)> sleepUntil;  // empty: sleep on the real clock
};

// Plays `utterance` on `audio` and shows `track` until both are done. `sink` (if any) receives
// each frame (the mouth region, for a compositor) at the moment it goes on screen.
AvStats playWithFace(const synth::Utterance& utterance, const synth::VisemeTrack& track,
                     const synth::ImageBase& base, synth::VisemeId rest, AudioClock& audio,
                     const PlaybackOptions& options, FrameSink* sink = nullptr,
                     const Pacing& pacing = {});

}  // namespace rosto::playback
