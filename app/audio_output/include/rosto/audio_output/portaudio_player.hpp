#pragma once

// Audio playback with PortAudio in callback mode, and the audio clock that the video follows.
// One stream stays open for the player's whole life (opening a stream can stall for a second on
// some systems): between utterances it plays silence, and each utterance is handed over to the
// callback, which takes it at its next buffer. The callback never waits (it only try-locks the
// hand-over), never allocates or frees, and publishes its timing through atomics. Without a
// usable device (no sound card, device lost) playback goes on against the wall clock with a
// warning, so the kiosk keeps talking with its face.

#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "rosto/core/clock.hpp"
#include "rosto/core/log.hpp"
#include "rosto/playback/audio_clock.hpp"
#include "rosto/synth/speech.hpp"

namespace rosto::audio_output {

// The sample being heard now, from the DAC time of the latest buffer: `bufferStart` is the first
// sample of the buffer that reaches the DAC at `dacTime` (stream time, seconds).
double heardSample(double bufferStart, double dacTime, double streamTime, int sampleRate);

// When a buffer reaches the DAC: as the host API reports it, or, where it reports none (0), one
// output latency after the callback's current time.
double bufferDacTime(double reportedDac, double currentTime, double latencyS);

// The barge-in fade (playback::kStopFadeMs) in whole samples at `sampleRate`.
size_t fadeSamples(int sampleRate);

// The timing of the latest buffer the callback filled: which utterance, its first sample (counted
// on through the silence after the utterance's end), how many of the utterance's samples were
// delivered, and when the buffer reaches the DAC (stream time, seconds).
struct BufferTiming {
    uint32_t generation = 0;
    double dacTime = 0;
    double bufferStart = 0;
    double delivered = 0;
};

// The sample of utterance `generation` (of `count` samples) heard at `streamTime`; nothing while
// the latest buffer is of an earlier utterance.
std::optional<double> heardSampleOf(const BufferTiming& timing, uint32_t generation, size_t count,
                                    double streamTime, int sampleRate);

// Notices a clock that stopped: stalled() once the heard time has not moved for `limit` of
// `now`.
class StallWatch {
  public:
    explicit StallWatch(core::Seconds limit = {}) : limit_(limit) {}
    bool stalled(double heardMs, core::Seconds now);

  private:
    core::Seconds limit_;
    bool watching_ = false;
    double lastHeardMs_ = 0;
    core::Seconds since_{0};
};

// How long the heard time may stand still mid-utterance, beyond the output latency, before the
// player goes on against the wall clock. PulseAudio holds the first buffers of a stream for up to
// two seconds.
inline constexpr core::Seconds kStall{3};

// What the callback shares with the player. Exposed so tests can drive the callback directly.
struct PlaybackState {
    // The hand-over: written by submit() under the lock, taken by the callback with try_lock.
    std::mutex handover;
    std::vector<int16_t> incoming;  // after a take, the previous utterance (freed by submit())
    uint32_t incomingGeneration = 0;
    bool hasIncoming = false;

    // The callback's own: the utterance playing and where it is.
    std::vector<int16_t> current;
    uint32_t currentGeneration = 0;
    size_t next = 0;
    size_t stoppedAt = kNotStopped;

    int sampleRate = 0;
    std::atomic<float> gain{1.0f};               // the volume, 0..1
    std::atomic<uint32_t> stopGeneration{0};     // the utterance to fade out (barge-in)
    std::atomic<uint32_t> drainedGeneration{0};  // the last utterance delivered to its end
    static constexpr size_t kNotStopped = static_cast<size_t>(-1);
    std::atomic<size_t> stoppedAtSample{kNotStopped};  // of the current utterance

    // Timing of the latest buffer, published with a sequence counter (a seqlock): which
    // utterance, its first sample, how many samples of it were delivered, when it reaches the DAC.
    std::atomic<uint32_t> sequence{0};
    std::atomic<uint32_t> timedGeneration{0};
    std::atomic<double> dacTime{0};
    std::atomic<double> bufferStart{0};
    std::atomic<double> delivered{0};
    std::atomic<double> latencyS{0};  // the stream's output latency, once it is open

    // The latest buffer's timing, read consistently.
    BufferTiming latestTiming() const;

    // Queues `samples` as utterance number `generation` (> every earlier one).
    void submit(const std::vector<int16_t>& samples, uint32_t generation);
};

// The callback's work: fills `out` (mono int16) with `frames` samples: the current utterance,
// faded out after a stop, then silence.
void fillBuffer(PlaybackState& state, int16_t* out, unsigned long frames, double dacTime);

// The speech heard through the default PortAudio device; the master clock of the sync loop.
class PortAudioPlayer : public playback::AudioClock {
  public:
    explicit PortAudioPlayer(core::WarningSink warn, core::Clock wallClock = core::steadySeconds);
    ~PortAudioPlayer() override;
    PortAudioPlayer(const PortAudioPlayer&) = delete;
    PortAudioPlayer& operator=(const PortAudioPlayer&) = delete;

    // Opens the stream ahead of the first utterance, so that it does not wait for the device.
    void prepare(int sampleRate);
    // Copies the utterance's samples: it need not outlive the call.
    void play(const synth::Utterance& utterance) override;
    void stop() override;
    core::Millis heard() override { return core::Millis(heardMs()); }
    bool finished() override;
    core::Millis stoppedAt() const override { return core::Millis(stoppedAtMs()); }
    bool usingWallClock() const override { return wallClock_; }
    double outputLatencyMs() const { return latencyMs_; }
    // 0..1, from the next buffer on.
    void setVolume(double gain) override;

  private:
    bool openStream(int sampleRate);
    void fallBackToWallClock(const std::string& why, double fromMs);
    void closeStream();
    double heardMs();
    double stoppedAtMs() const;
    double endMs() const;

    core::WarningSink warn_;
    core::Clock clock_;              // seconds: the stall watch's, and the fallback's
    playback::WallClockAudio wall_;  // the time while there is no device
    PlaybackState state_;
    void* stream_ = nullptr;
    int streamRate_ = 0;
    bool initialised_ = false;
    bool wallClock_ = false;
    uint32_t generation_ = 0;  // of the utterance last played
    int sampleRate_ = 0;
    size_t count_ = 0;
    double durationMs_ = 0;
    double latencyMs_ = 0;
    bool stopped_ = false;
    double stopMs_ = 0;
    double lastHeardMs_ = 0;  // the audio clock is kept monotonic
    StallWatch stall_;
    std::string lastWarning_;  // a kiosk without a device warns once, not at every utterance
};

}  // namespace rosto::audio_output
