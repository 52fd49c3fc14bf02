#pragma once

// Audio playback with PortAudio in callback mode, and the audio clock that the video follows.
// The callback only copies preloaded samples and publishes its timing through atomics: no lock,
// no allocation. Without a usable device (no sound card, device lost) playback goes on against
// the wall clock with a warning, so the kiosk keeps talking with its face.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <vector>

#include "rosto/synth/speech.hpp"

namespace rosto::app {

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

    static constexpr int kFadeMs = 10;  // a stop fades out over this, then silence

    // Ready to play `u` from its start (not while a stream is running on this state).
    void reset(const Utterance& u);
};

// The callback's work: fills `out` (mono int16) with `frames` samples, fading out after a stop.
// Returns true while there is more to play.
bool fillBuffer(PlaybackState& state, int16_t* out, unsigned long frames, double dacTime);

class AudioPlayer {
  public:
    using Clock = std::function<double()>;      // seconds, monotonic: injectable for tests
    enum class Output { DefaultDevice, None };  // None: the wall clock only (tests, silent kiosks)

    explicit AudioPlayer(WarningSink warn, Clock wallClock = {},
                         Output output = Output::DefaultDevice);
    ~AudioPlayer();
    AudioPlayer(const AudioPlayer&) = delete;
    AudioPlayer& operator=(const AudioPlayer&) = delete;

    // Starts playing (returns at once). The utterance must outlive the playback.
    void play(const Utterance& utterance);
    // Barge-in: silence within PlaybackState::kFadeMs of audio plus the output latency.
    void stop();
    // Milliseconds into the utterance being heard now: the master clock.
    double heardMs();
    bool finished();
    bool usingWallClock() const { return wallClock_; }
    double outputLatencyMs() const { return latencyMs_; }
    // The time the stop took effect, in ms into the utterance (after stop()).
    double stoppedAtMs() const;

  private:
    void fallBackToWallClock(const std::string& why, double fromMs);
    void closeStream();

    WarningSink warn_;
    Clock clock_;
    Output output_;
    PlaybackState state_;
    void* stream_ = nullptr;
    bool initialised_ = false;
    bool wallClock_ = false;
    double wallStart_ = 0;   // clock_() when the wall-clock playback (re)started
    double wallFromMs_ = 0;  // utterance time at wallStart_
    double durationMs_ = 0;
    double latencyMs_ = 0;
    bool stopped_ = false;
    double stopMs_ = 0;
    double lastHeardMs_ = 0;  // the audio clock is kept monotonic
};

}  // namespace rosto::app
