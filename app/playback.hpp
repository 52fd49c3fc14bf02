#pragma once

// Speech played with the face in sync: the audio clock is the master; each frame is rendered for
// the moment it will be on screen (the next display refresh) and, at that moment, its time is
// compared with the audio time being heard.

#include <functional>
#include <optional>

#include "audio_output.hpp"
#include "rosto/synth/image_base.hpp"
#include "rosto/synth/renderer.hpp"
#include "rosto/synth/viseme_track.hpp"

namespace rosto::app {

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

// Plays `utterance` on `player` and shows `track` until both are done. `present` receives each
// frame (the mouth region, for a compositor) at the moment it goes on screen; `sleepUntil` waits
// for a refresh instant (seconds, on `now`'s clock): both injectable for tests.
AvStats playWithFace(const Utterance& utterance, const VisemeTrack& track, const ImageBase& base,
                     VisemeId rest, AudioPlayer& player, const PlaybackOptions& options,
                     const std::function<void(const RgbaImage&)>& present = {},
                     const std::function<double()>& now = {},
                     const std::function<void(double)>& sleepUntil = {});

}  // namespace rosto::app
