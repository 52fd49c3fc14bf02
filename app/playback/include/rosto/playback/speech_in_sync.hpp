#pragma once

// One utterance spoken with the face in sync, stepped once a frame by whoever owns the screen:
// the kiosk, `rosto say --play` (through playWithFace) and `rosto soak` alike. The audio clock
// is the master: each frame is drawn for the moment it will be on screen and, at that moment,
// compared with the audio being heard. A barge-in stops the sound and closes the mouth through
// synth::interruptedAt, the same way everywhere.

#include <optional>

#include "rosto/core/clock.hpp"
#include "rosto/core/frame_rate.hpp"
#include "rosto/playback/audio_clock.hpp"
#include "rosto/synth/image_base.hpp"
#include "rosto/synth/renderer.hpp"
#include "rosto/synth/viseme_track.hpp"

namespace rosto::playback {

// Audio lag per frame: the frame's time minus the audio time heard when it is shown. ATSC IS-191
// allows audio at most 15 ms early (lag -15) and 45 ms late (lag +45).
struct AvStats {
    int frames = 0;
    double meanLagMs = 0;
    double meanAbsLagMs = 0;
    double worstLagMs = 0;  // largest in magnitude, with its sign
    double minLagMs = 0;
    double maxLagMs = 0;
    bool withinAtsc() const { return frames > 0 && minLagMs >= -15 && maxLagMs <= 45; }
    void add(double lagMs);
};

class SpeechInSync {
  public:
    // `audio` and `base` must outlive this; `clock` is the wall clock that carries the face on
    // once the sound has ended (its tail, or a barge-in's ramp to rest); `framePeriod` is the
    // screen's, which bounds the lead learnt to two frames.
    SpeechInSync(const synth::ImageBase& base, synth::VisemeId rest, AudioClock& audio,
                 core::Clock clock = core::steadySeconds, core::Millis restRamp = core::Millis(120),
                 core::Seconds framePeriod = core::framePeriodAt(core::kKioskRefreshHz));

    // Starts playing `utterance` (which must outlive its playback) with its viseme track; the
    // statistics start afresh.
    void start(const synth::Utterance& utterance, synth::VisemeTrack track);
    // Barge-in: the sound stops, the mouth closes to rest from the pose it has now.
    void interrupt();
    bool interrupted() const { return interrupted_; }

    // The utterance time now: the audio heard while the sound plays, then the wall clock.
    core::Millis mediaTime();
    // The mouth for the frame that goes on screen `lead` from now, drawn into `mouth`; the
    // utterance time it shows. Nothing once the face has finished (the base face's mouth is
    // the rest pose).
    std::optional<core::Millis> draw(core::Millis lead, synth::RgbaImage& mouth);
    // The frame drawn last is on screen now: its A/V lag, while sound is heard.
    std::optional<core::Millis> shown();

    // The sound has been heard to its end (or to the end of a stop's fade), as of the last
    // draw() or mediaTime().
    bool heardAll() const { return finishedAt_.has_value(); }
    // How long drawing a frame and putting it on screen takes, learnt from the lags measured:
    // the lead to draw with where the refresh is not known in advance.
    core::Millis estimatedLead() const { return lead_; }
    const AvStats& stats() const { return stats_; }
    // The track the mouth follows: the utterance's, or what a barge-in left of it.
    const synth::VisemeTrack& track() const { return shown_; }

  private:
    const synth::ImageBase& base_;
    synth::VisemeId rest_;
    AudioClock& audio_;
    core::Clock clock_;
    core::Millis restRamp_;
    core::Millis maxLead_;
    synth::Renderer renderer_;
    synth::VisemeTrack track_;
    synth::VisemeTrack shown_;  // the track, or what a barge-in left of it
    bool interrupted_ = false;
    std::optional<core::Seconds> finishedAt_;  // clock_() when the sound ended
    core::Millis heardAtFinish_{0};
    core::Millis audioEnd_{0};
    core::Millis previous_{0};
    std::optional<core::Millis> drawnFor_;  // the utterance time of the frame drawn last
    bool drawnWhileRunning_ = false;
    core::Millis lead_{8};
    AvStats stats_;
};

}  // namespace rosto::playback
