#pragma once

// Audio playback with PortAudio in callback mode, and the audio clock that the video follows.
// The callback only copies preloaded samples and publishes its timing through atomics: no lock,
// no allocation. Without a usable device (no sound card, device lost) playback goes on against
// the wall clock with a warning, so the kiosk keeps talking with its face.

#include <atomic>
#include <cstdint>
#include <string>

#include "rosto/core/clock.hpp"
#include "rosto/core/log.hpp"
#include "rosto/playback/audio_clock.hpp"
#include "rosto/synth/speech.hpp"

namespace rosto::audio_output {

// The sample being heard now, from the DAC time of the latest buffer: `bufferStart` is the first
// sample of the buffer that reaches the DAC at `dacTime` (stream time, seconds).
double heardSample(double bufferStart, double dacTime, double streamTime, int sampleRate);

// What the callback shares with the player. Exposed so tests can drive the callback directly.
struct PlaybackState {
    const int16_t* samples = nullptr;
    size_t count = 0;
    int sampleRate = 0;
    std::atomic<size_t> next{0};  // next sample to deliver
    std::atomic<bool> stopRequested{false};
    static constexpr size_t kNotStopped = static_cast<size_t>(-1);
    std::atomic<size_t> stoppedAt{kNotStopped};  // sample at which the stop took effect
    std::atomic<bool> drained{false};            // everything (or the fade after a stop) delivered
    // Timing of the latest buffer, published with a sequence counter (a seqlock).
    std::atomic<uint32_t> sequence{0};
    std::atomic<double> dacTime{0};
    std::atomic<double> bufferStart{0};

    // Ready to play `u` from its start (not while a stream is running on this state).
    void reset(const synth::Utterance& u);
};

// The callback's work: fills `out` (mono int16) with `frames` samples, fading out after a stop.
// Returns true while there is more to play.
bool fillBuffer(PlaybackState& state, int16_t* out, unsigned long frames, double dacTime);

// The speech heard through the default PortAudio device; the master clock of the sync loop.
class PortAudioPlayer : public playback::AudioClock {
  public:
    explicit PortAudioPlayer(core::WarningSink warn, core::Clock wallClock = core::steadySeconds);
    ~PortAudioPlayer() override;
    PortAudioPlayer(const PortAudioPlayer&) = delete;
    PortAudioPlayer& operator=(const PortAudioPlayer&) = delete;

    void play(const synth::Utterance& utterance) override;
    void stop() override;
    double heardMs() override;
    bool finished() override;
    double stoppedAtMs() const override;
    bool usingWallClock() const override { return wallClock_; }
    double outputLatencyMs() const { return latencyMs_; }

  private:
    void fallBackToWallClock(const std::string& why, double fromMs);
    void closeStream();
    double endMs() const;

    core::WarningSink warn_;
    playback::WallClockAudio wall_;  // the time while there is no device
    PlaybackState state_;
    void* stream_ = nullptr;
    bool initialised_ = false;
    bool wallClock_ = false;
    double durationMs_ = 0;
    double latencyMs_ = 0;
    bool stopped_ = false;
    double stopMs_ = 0;
    double lastHeardMs_ = 0;   // the audio clock is kept monotonic
    std::string lastWarning_;  // a kiosk without a device warns once, not at every utterance
};

}  // namespace rosto::audio_output
