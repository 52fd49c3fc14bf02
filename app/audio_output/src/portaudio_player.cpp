#include "rosto/audio_output/portaudio_player.hpp"

#include <dlfcn.h>
#include <portaudio.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace rosto::audio_output {

namespace {

constexpr size_t kNotStopped = PlaybackState::kNotStopped;
constexpr unsigned long kFramesPerBuffer = 256;  // 11.6 ms at 22050 Hz

// ALSA and JACK print pages of probing noise to stderr when PortAudio starts on a machine
// without sound hardware; the kiosk's log should carry our one-line warning instead. Both
// libraries take a handler for their messages; they are reached through the symbols PortAudio
// already loaded, so silencing them adds no build dependency and never touches the process's
// stderr (other threads keep logging).
void ignoreAlsaMessage(const char*, int, const char*, int, const char*, ...) {}
void ignoreJackMessage(const char*) {}

void silenceAudioLibraries() {
    static const bool done = [] {
        using AlsaHandler = void (*)(const char*, int, const char*, int, const char*, ...);
        using JackHandler = void (*)(const char*);
        if (void* f = ::dlsym(RTLD_DEFAULT, "snd_lib_error_set_handler")) {
            reinterpret_cast<int (*)(AlsaHandler)>(f)(ignoreAlsaMessage);
        }
        for (const char* name : {"jack_set_error_function", "jack_set_info_function"}) {
            if (void* f = ::dlsym(RTLD_DEFAULT, name)) {
                reinterpret_cast<void (*)(JackHandler)>(f)(ignoreJackMessage);
            }
        }
        return true;
    }();
    (void)done;
}

int onAudio(const void*, void* output, unsigned long frames, const PaStreamCallbackTimeInfo* time,
            PaStreamCallbackFlags, void* user) {
    auto* state = static_cast<PlaybackState*>(user);
    fillBuffer(*state, static_cast<int16_t*>(output), frames,
               bufferDacTime(time->outputBufferDacTime, time->currentTime,
                             state->latencyS.load(std::memory_order_relaxed)));
    return paContinue;  // the stream plays silence between utterances
}

}  // namespace

void PlaybackState::submit(const std::vector<int16_t>& samples, uint32_t generation) {
    const std::lock_guard<std::mutex> lock(handover);
    incoming = samples;  // the previous utterance is freed here, never in the callback
    incomingGeneration = generation;
    hasIncoming = true;
}

size_t fadeSamples(int sampleRate) {
    return static_cast<size_t>(sampleRate * playback::kStopFadeMs / 1000);
}

double heardSample(double bufferStart, double dacTime, double streamTime, int sampleRate) {
    return bufferStart + (streamTime - dacTime) * sampleRate;
}

double bufferDacTime(double reportedDac, double currentTime, double latencyS) {
    return reportedDac > 0 ? reportedDac : currentTime + latencyS;
}

BufferTiming PlaybackState::latestTiming() const {
    BufferTiming t;
    for (;;) {
        const uint32_t before = sequence.load(std::memory_order_acquire);
        t.generation = timedGeneration.load(std::memory_order_relaxed);
        t.dacTime = dacTime.load(std::memory_order_relaxed);
        t.bufferStart = bufferStart.load(std::memory_order_relaxed);
        t.delivered = delivered.load(std::memory_order_relaxed);
        std::atomic_thread_fence(std::memory_order_acquire);
        if ((before & 1u) == 0 && sequence.load(std::memory_order_relaxed) == before) {
            return t;
        }
    }
}

std::optional<double> heardSampleOf(const BufferTiming& t, uint32_t generation, size_t count,
                                    double streamTime, int sampleRate) {
    if (t.generation != generation) {
        return std::nullopt;  // the callback has not taken this utterance yet
    }
    return std::clamp(heardSample(t.bufferStart, t.dacTime, streamTime, sampleRate), 0.0,
                      std::min(t.delivered, static_cast<double>(count)));
}

bool StallWatch::stalled(double heardMs, core::Seconds now) {
    if (!watching_ || heardMs > lastHeardMs_) {
        watching_ = true;
        lastHeardMs_ = heardMs;
        since_ = now;
        return false;
    }
    return now - since_ > limit_;
}

void fillBuffer(PlaybackState& s, int16_t* out, unsigned long frames, double dacTime) {
    if (s.handover.try_lock()) {  // busy: the new utterance starts one buffer later
        if (s.hasIncoming) {
            std::swap(s.current, s.incoming);
            s.currentGeneration = s.incomingGeneration;
            s.hasIncoming = false;
            s.next = 0;
            s.stoppedAt = kNotStopped;
            s.stoppedAtSample.store(kNotStopped, std::memory_order_relaxed);
        }
        s.handover.unlock();
    }
    const size_t position = s.next;
    const size_t count = s.current.size();
    if (s.stoppedAt == kNotStopped &&
        s.stopGeneration.load(std::memory_order_acquire) == s.currentGeneration &&
        s.currentGeneration != 0) {
        s.stoppedAt = std::min(position, count);
        s.stoppedAtSample.store(s.stoppedAt, std::memory_order_release);
    }
    const size_t fade = fadeSamples(s.sampleRate);
    const size_t end = s.stoppedAt == kNotStopped ? count : std::min(count, s.stoppedAt + fade);
    const float volume = s.gain.load(std::memory_order_relaxed);
    for (unsigned long i = 0; i < frames; ++i) {
        const size_t index = position + i;
        if (index >= end) {
            out[i] = 0;
            continue;
        }
        double gain = volume;
        if (s.stoppedAt != kNotStopped) {
            gain *= 1.0 - static_cast<double>(index - s.stoppedAt) / static_cast<double>(fade);
        }
        out[i] = gain == 1.0 ? s.current[index]
                             : static_cast<int16_t>(std::lround(s.current[index] * gain));
    }
    // The position runs on through the silence after the end, so that the buffers' timing keeps
    // saying which sample of the utterance's time line reaches the DAC when: on a device whose
    // DAC time is ahead of its stream time (PulseAudio's, by its latency) the end of the
    // utterance is heard only once the silence after it is on its way.
    s.next = position + frames;
    // Publish which utterance and sample this buffer starts with and when it reaches the DAC.
    const uint32_t sequence = s.sequence.load(std::memory_order_relaxed);
    s.sequence.store(sequence + 1, std::memory_order_relaxed);
    std::atomic_thread_fence(std::memory_order_release);
    s.timedGeneration.store(s.currentGeneration, std::memory_order_relaxed);
    s.dacTime.store(dacTime, std::memory_order_relaxed);
    s.bufferStart.store(static_cast<double>(position), std::memory_order_relaxed);
    s.delivered.store(static_cast<double>(std::min(position + frames, end)),
                      std::memory_order_relaxed);
    s.sequence.store(sequence + 2, std::memory_order_release);
    if (position + frames >= end && s.currentGeneration != 0) {
        s.drainedGeneration.store(s.currentGeneration, std::memory_order_release);
    }
}

PortAudioPlayer::PortAudioPlayer(core::WarningSink warn, core::Clock wallClock)
    : warn_(std::move(warn)), clock_(std::move(wallClock)), wall_(clock_) {}

PortAudioPlayer::~PortAudioPlayer() {
    closeStream();
    if (initialised_) {
        Pa_Terminate();
    }
}

void PortAudioPlayer::closeStream() {
    if (stream_ != nullptr) {
        Pa_AbortStream(stream_);
        Pa_CloseStream(stream_);
        stream_ = nullptr;
        streamRate_ = 0;
    }
}

// A lost stream is left as it is: it is closed by the next play() or the destructor, never
// from inside the clock's read.
void PortAudioPlayer::fallBackToWallClock(const std::string& why, double fromMs) {
    if (warn_ && why != lastWarning_) {
        warn_(why + "; going on against the wall clock, without sound");
    }
    lastWarning_ = why;
    wallClock_ = true;
    wall_.continueFrom(durationMs_, fromMs);
    if (stopped_) {
        wall_.stop();
    }
}

// A running stream at `sampleRate`, opened if need be; false (with the reason warned) if there
// is no device to open.
bool PortAudioPlayer::openStream(int sampleRate) {
    if (stream_ != nullptr && streamRate_ == sampleRate && Pa_IsStreamActive(stream_) == 1) {
        return true;
    }
    closeStream();  // lost, or at another rate
    silenceAudioLibraries();
    if (!initialised_) {
        if (const PaError e = Pa_Initialize(); e != paNoError) {
            fallBackToWallClock(
                std::string("audio: PortAudio could not start (") + Pa_GetErrorText(e) + ")", 0);
            return false;
        }
        initialised_ = true;
    }
    if (Pa_GetDefaultOutputDevice() == paNoDevice) {
        fallBackToWallClock("audio: no output device", 0);
        return false;
    }
    state_.sampleRate = sampleRate;
    PaStream* stream = nullptr;
    PaError e = Pa_OpenDefaultStream(&stream, 0, 1, paInt16, sampleRate, kFramesPerBuffer, onAudio,
                                     &state_);
    if (e == paNoError) {
        stream_ = stream;
        streamRate_ = sampleRate;
        e = Pa_StartStream(stream);
    }
    if (e != paNoError) {
        fallBackToWallClock(
            std::string("audio: cannot play on the default device (") + Pa_GetErrorText(e) + ")",
            0);
        return false;
    }
    if (const PaStreamInfo* info = Pa_GetStreamInfo(stream_)) {
        latencyMs_ = info->outputLatency * 1000;
        state_.latencyS.store(info->outputLatency, std::memory_order_relaxed);
    }
    lastWarning_.clear();  // the device works (again): a later loss is news
    return true;
}

void PortAudioPlayer::prepare(int sampleRate) {
    if (sampleRate > 0) {
        const bool wasWallClock = wallClock_;
        openStream(sampleRate);
        wallClock_ = wasWallClock;  // until an utterance plays, nothing is heard either way
    }
}

void PortAudioPlayer::play(const synth::Utterance& u) {
    stopped_ = false;
    wallClock_ = false;
    durationMs_ = u.audioMs();
    lastHeardMs_ = 0;
    sampleRate_ = u.sampleRate;
    count_ = u.samples.size();
    ++generation_;
    // Handed over first: a stream opened here starts with the utterance, not with silence.
    state_.submit(u.samples, generation_);
    openStream(u.sampleRate);
    stall_ = StallWatch(kStall + core::Millis(latencyMs_));
}

void PortAudioPlayer::setVolume(double gain) {
    state_.gain.store(static_cast<float>(std::clamp(gain, 0.0, 1.0)), std::memory_order_relaxed);
}

double PortAudioPlayer::endMs() const {
    // the fade in whole samples, as the callback plays it (220 at 22 050 Hz: 9.98 ms, not 10),
    // or the end would never be heard and the player never finished
    return stopped_ ? std::min(durationMs_,
                               stoppedAtMs() + static_cast<double>(fadeSamples(sampleRate_)) *
                                                   1000 / sampleRate_)
                    : durationMs_;
}

double PortAudioPlayer::heardMs() {
    if (wallClock_) {
        return wall_.heard().count();
    }
    const double end = endMs();
    if (stream_ == nullptr || generation_ == 0) {
        return 0;
    }
    const BufferTiming timing = state_.latestTiming();
    if (Pa_IsStreamActive(stream_) != 1) {
        fallBackToWallClock("audio: the output device stopped mid-utterance", lastHeardMs_);
        return wall_.heard().count();
    }
    const std::optional<double> sample =
        heardSampleOf(timing, generation_, count_, Pa_GetStreamTime(stream_), sampleRate_);
    // A clock never runs backwards: a late buffer's DAC time can put the estimate a few ms behind
    // the last one; hold it instead.
    const double ms =
        std::min(std::max(lastHeardMs_, sample ? *sample * 1000 / sampleRate_ : 0.0), end);
    lastHeardMs_ = ms;
    // A device that takes no more samples (suspended, stalled) must not hold the session: the
    // utterance goes on against the wall clock from what was heard.
    if (ms < end && stall_.stalled(ms, clock_())) {
        fallBackToWallClock("audio: the output device stalled mid-utterance", ms);
        return wall_.heard().count();
    }
    return ms;
}

bool PortAudioPlayer::finished() {
    if (wallClock_) {
        return wall_.finished();
    }
    if (generation_ == 0) {
        return true;
    }
    if (stream_ == nullptr) {
        return false;
    }
    const double heard = heardMs();
    if (wallClock_) {
        return wall_.finished();
    }
    return state_.drainedGeneration.load(std::memory_order_acquire) == generation_ &&
           heard >= endMs() - 1e-9;
}

void PortAudioPlayer::stop() {
    if (stopped_) {
        return;
    }
    stopMs_ = heardMs();
    stopped_ = true;
    if (wallClock_) {
        wall_.stop();
    }
    state_.stopGeneration.store(generation_, std::memory_order_release);
}

double PortAudioPlayer::stoppedAtMs() const {
    if (wallClock_) {
        return wall_.stoppedAt().count();
    }
    const size_t at = state_.stoppedAtSample.load(std::memory_order_acquire);
    if (at != kNotStopped && sampleRate_ > 0 &&
        state_.timedGeneration.load(std::memory_order_acquire) == generation_) {
        return static_cast<double>(at) * 1000 / sampleRate_;
    }
    return stopMs_;
}

}  // namespace rosto::audio_output
