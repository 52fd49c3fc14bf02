#pragma once

// What the sync loop needs of an audio output: start an utterance, stop it (barge-in), and the
// time being heard, which is the master clock the face follows. The PortAudio player is one
// implementation (audio_output); WallClockAudio, silent, is another.

#include "rosto/core/clock.hpp"
#include "rosto/synth/speech.hpp"

namespace rosto::playback {

// A stop fades the sound out over this much audio, then silence.
inline constexpr double kStopFadeMs = 10;

class AudioClock {
  public:
    virtual ~AudioClock() = default;
    // Starts playing (returns at once). The utterance must outlive the playback.
    virtual void play(const synth::Utterance& utterance) = 0;
    // Barge-in: silence within kStopFadeMs of audio plus the output latency.
    virtual void stop() = 0;
    // How far into the utterance the sound being heard now is; never runs backwards.
    virtual core::Millis heard() = 0;
    // Everything (or, after stop(), the fade) has been heard.
    virtual bool finished() = 0;
    // Where the stop took effect, into the utterance (after stop()).
    virtual core::Millis stoppedAt() const = 0;
    // True when no sound is heard and the time is the wall clock's.
    virtual bool usingWallClock() const = 0;
    // The loudness of what is played from now on, 0..1 (an output without sound ignores it).
    virtual void setVolume(double gain) { (void)gain; }
};

// Silent playback whose time runs on a clock: for captions-only kiosks, tests, and for a player
// whose device was lost mid-utterance (continueFrom).
class WallClockAudio : public AudioClock {
  public:
    explicit WallClockAudio(core::Clock clock = core::steadySeconds);

    void play(const synth::Utterance& utterance) override;
    void stop() override;
    core::Millis heard() override { return core::Millis(heardMs()); }
    bool finished() override;
    core::Millis stoppedAt() const override { return core::Millis(stopMs_); }
    bool usingWallClock() const override { return true; }

    // Goes on with an utterance of `durationMs` from `fromMs`, as of now.
    void continueFrom(double durationMs, double fromMs);

  private:
    double heardMs() const;
    double endMs() const;

    core::Clock clock_;
    core::Seconds startedAt_{0};  // clock_() when playing (re)started
    double fromMs_ = 0;           // utterance time at startedAt_
    double durationMs_ = 0;
    bool stopped_ = false;
    double stopMs_ = 0;
};

}  // namespace rosto::playback
