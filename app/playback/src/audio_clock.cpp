#include "rosto/playback/audio_clock.hpp"

#include <algorithm>

namespace rosto::playback {

WallClockAudio::WallClockAudio(core::Clock clock) : clock_(std::move(clock)) {}

void WallClockAudio::play(const synth::Utterance& utterance) {
    continueFrom(utterance.audioMs(), 0);
}

void WallClockAudio::continueFrom(double durationMs, double fromMs) {
    durationMs_ = durationMs;
    fromMs_ = fromMs;
    startedAt_ = clock_();
    stopped_ = false;
    stopMs_ = 0;
}

double WallClockAudio::endMs() const {
    return stopped_ ? std::min(durationMs_, stopMs_ + kStopFadeMs) : durationMs_;
}

double WallClockAudio::heardMs() const {
    return std::min(endMs(), fromMs_ + core::Millis(clock_() - startedAt_).count());
}

bool WallClockAudio::finished() {
    return heardMs() >= endMs() - 1e-9;
}

void WallClockAudio::stop() {
    if (stopped_) {
        return;
    }
    stopMs_ = heardMs();
    stopped_ = true;
}

}  // namespace rosto::playback
