#include "rosto/audio_output/portaudio_player.hpp"

#include <dlfcn.h>
#include <portaudio.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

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
    // Some host APIs report no DAC time; then the buffer is heard one latency after now.
    const double dac =
        time->outputBufferDacTime > 0 ? time->outputBufferDacTime : time->currentTime;
    return fillBuffer(*state, static_cast<int16_t*>(output), frames, dac) ? paContinue : paComplete;
}

}  // namespace

void PlaybackState::reset(const synth::Utterance& u) {
    samples = u.samples.data();
    count = u.samples.size();
    sampleRate = u.sampleRate;
    next.store(0);
    stopRequested.store(false);
    stoppedAt.store(kNotStopped);
    drained.store(false);
    sequence.store(0);
}

double heardSample(double bufferStart, double dacTime, double streamTime, int sampleRate) {
    return bufferStart + (streamTime - dacTime) * sampleRate;
}

bool fillBuffer(PlaybackState& s, int16_t* out, unsigned long frames, double dacTime) {
    const size_t position = s.next.load(std::memory_order_relaxed);
    // Publish which sample this buffer starts with and when it reaches the DAC.
    const uint32_t sequence = s.sequence.load(std::memory_order_relaxed);
    s.sequence.store(sequence + 1, std::memory_order_relaxed);
    std::atomic_thread_fence(std::memory_order_release);
    s.dacTime.store(dacTime, std::memory_order_relaxed);
    s.bufferStart.store(static_cast<double>(position), std::memory_order_relaxed);
    s.sequence.store(sequence + 2, std::memory_order_release);

    size_t stoppedAt = s.stoppedAt.load(std::memory_order_relaxed);
    if (stoppedAt == kNotStopped && s.stopRequested.load(std::memory_order_acquire)) {
        stoppedAt = position;
        s.stoppedAt.store(position, std::memory_order_release);
    }
    const size_t fade = static_cast<size_t>(s.sampleRate * playback::kStopFadeMs / 1000);
    const size_t end = stoppedAt == kNotStopped ? s.count : std::min(s.count, stoppedAt + fade);
    for (unsigned long i = 0; i < frames; ++i) {
        const size_t index = position + i;
        if (index >= end) {
            out[i] = 0;
        } else if (stoppedAt != kNotStopped) {
            const double gain =
                1.0 - static_cast<double>(index - stoppedAt) / static_cast<double>(fade);
            out[i] = static_cast<int16_t>(std::lround(s.samples[index] * gain));
        } else {
            out[i] = s.samples[index];
        }
    }
    s.next.store(position + frames, std::memory_order_release);
    const bool more = position + frames < end;
    if (!more) {
        s.drained.store(true, std::memory_order_release);
    }
    return more;
}

PortAudioPlayer::PortAudioPlayer(core::WarningSink warn, core::Clock wallClock)
    : warn_(std::move(warn)), wall_(std::move(wallClock)) {}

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
    }
}

// The stream is left open (it may be in any state): it is closed by the next play() or the
// destructor, never from inside the clock's read.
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

void PortAudioPlayer::play(const synth::Utterance& u) {
    closeStream();
    stopped_ = false;
    wallClock_ = false;
    state_.reset(u);
    durationMs_ = u.audioMs();
    lastHeardMs_ = 0;

    silenceAudioLibraries();
    if (!initialised_) {
        if (const PaError e = Pa_Initialize(); e != paNoError) {
            fallBackToWallClock(
                std::string("audio: PortAudio could not start (") + Pa_GetErrorText(e) + ")", 0);
            return;
        }
        initialised_ = true;
    }
    if (Pa_GetDefaultOutputDevice() == paNoDevice) {
        fallBackToWallClock("audio: no output device", 0);
        return;
    }
    PaStream* stream = nullptr;
    PaError e = Pa_OpenDefaultStream(&stream, 0, 1, paInt16, u.sampleRate, kFramesPerBuffer,
                                     onAudio, &state_);
    if (e == paNoError) {
        stream_ = stream;
        e = Pa_StartStream(stream);
    }
    if (e != paNoError) {
        fallBackToWallClock(
            std::string("audio: cannot play on the default device (") + Pa_GetErrorText(e) + ")",
            0);
        return;
    }
    if (const PaStreamInfo* info = Pa_GetStreamInfo(stream_)) {
        latencyMs_ = info->outputLatency * 1000;
    }
    lastWarning_.clear();  // the device works (again): a later loss is news
}

double PortAudioPlayer::endMs() const {
    return stopped_ ? stoppedAtMs() + playback::kStopFadeMs : durationMs_;
}

double PortAudioPlayer::heardMs() {
    if (wallClock_) {
        return wall_.heardMs();
    }
    const double end = endMs();
    if (stream_ == nullptr) {
        return 0;
    }
    uint32_t before = 0;
    double dac = 0;
    double start = 0;
    for (;;) {
        before = state_.sequence.load(std::memory_order_acquire);
        dac = state_.dacTime.load(std::memory_order_relaxed);
        start = state_.bufferStart.load(std::memory_order_relaxed);
        std::atomic_thread_fence(std::memory_order_acquire);
        if ((before & 1u) == 0 && state_.sequence.load(std::memory_order_relaxed) == before) {
            break;
        }
    }
    if (before == 0) {
        return 0;  // no buffer has been requested yet
    }
    if (state_.drained.load() && Pa_IsStreamActive(stream_) != 1) {
        lastHeardMs_ = end;  // the device played it all and stopped: all of it was heard
        return end;
    }
    const double delivered = static_cast<double>(state_.next.load(std::memory_order_acquire));
    const double sample =
        std::clamp(heardSample(start, dac, Pa_GetStreamTime(stream_), state_.sampleRate), 0.0,
                   std::min(delivered, static_cast<double>(state_.count)));
    // A clock never runs backwards: a late buffer's DAC time can put the estimate a few ms behind
    // the last one; hold it instead.
    const double ms = std::max(lastHeardMs_, sample * 1000 / state_.sampleRate);
    lastHeardMs_ = ms;
    if (Pa_IsStreamActive(stream_) != 1 && !state_.drained.load()) {
        fallBackToWallClock("audio: the output device stopped mid-utterance", ms);
    }
    return std::min(ms, end);
}

bool PortAudioPlayer::finished() {
    if (wallClock_) {
        return wall_.finished();
    }
    if (stream_ != nullptr && state_.drained.load() && Pa_IsStreamActive(stream_) != 1) {
        return true;
    }
    return heardMs() >= endMs() - 1e-9;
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
    state_.stopRequested.store(true, std::memory_order_release);
}

double PortAudioPlayer::stoppedAtMs() const {
    if (wallClock_) {
        return wall_.stoppedAtMs();
    }
    const size_t at = state_.stoppedAt.load(std::memory_order_acquire);
    if (at != kNotStopped && state_.sampleRate > 0) {
        return static_cast<double>(at) * 1000 / state_.sampleRate;
    }
    return stopMs_;
}

}  // namespace rosto::audio_output
