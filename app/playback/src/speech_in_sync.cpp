#include "rosto/playback/speech_in_sync.hpp"

#include <algorithm>
#include <cmath>

namespace rosto::playback {

void AvStats::add(double lagMs) {
    if (frames == 0) {
        minLagMs = maxLagMs = lagMs;
    }
    meanLagMs += (lagMs - meanLagMs) / (frames + 1);
    meanAbsLagMs += (std::abs(lagMs) - meanAbsLagMs) / (frames + 1);
    minLagMs = std::min(minLagMs, lagMs);
    maxLagMs = std::max(maxLagMs, lagMs);
    if (std::abs(lagMs) > std::abs(worstLagMs)) {
        worstLagMs = lagMs;
    }
    ++frames;
}

SpeechInSync::SpeechInSync(const synth::ImageBase& base, synth::VisemeId rest, AudioClock& audio,
                           core::Clock clock, core::Millis restRamp, core::Seconds framePeriod)
    : base_(base),
      rest_(rest),
      audio_(audio),
      clock_(clock ? std::move(clock) : core::Clock(core::steadySeconds)),
      restRamp_(restRamp),
      maxLead_(2 * framePeriod),
      renderer_(base) {}

void SpeechInSync::start(const synth::Utterance& utterance, synth::VisemeTrack track) {
    track_ = std::move(track);
    shown_ = track_;
    interrupted_ = false;
    finishedAt_.reset();
    heardAtFinish_ = previous_ = core::Millis(0);
    audioEnd_ = core::Millis(utterance.audioMs());
    drawnFor_.reset();
    stats_ = {};
    audio_.play(utterance);
}

void SpeechInSync::interrupt() {
    if (interrupted_) {
        return;
    }
    const core::Millis at = mediaTime();
    audio_.stop();
    shown_ = synth::interruptedAt(track_, at.count(), rest_, restRamp_.count());
    interrupted_ = true;
}

// The device is asked as little as it can be: on PulseAudio each question is a round trip to
// the sound server, and the audio thread waits for it.
core::Millis SpeechInSync::mediaTime() {
    if (finishedAt_) {
        return heardAtFinish_ + (clock_() - *finishedAt_);
    }
    const core::Millis heard = audio_.heard();
    // before the end, and not stopped, the sound cannot have finished
    if ((heard >= audioEnd_ || interrupted_) && audio_.finished()) {
        finishedAt_ = clock_();
        heardAtFinish_ = audio_.heard();
        return heardAtFinish_;
    }
    return heard;
}

std::optional<core::Millis> SpeechInSync::draw(core::Millis lead, synth::RgbaImage& mouth) {
    const core::Millis t = mediaTime();
    if (t >= core::Millis(shown_.endMs)) {
        drawnFor_.reset();
        return std::nullopt;
    }
    // Extrapolate to the screen only while the audio clock runs: a device that stalls
    // (PulseAudio does at stream start, for a second or two) must not be overtaken by the face.
    // While it stands still nothing is heard, so there is no sync to measure either.
    drawnWhileRunning_ = t > previous_ || finishedAt_;
    previous_ = t;
    drawnFor_ = drawnWhileRunning_ ? t + lead : t;
    renderer_.renderMouth(synth::poseAt(shown_, base_, drawnFor_->count()), mouth);
    return drawnFor_;
}

std::optional<core::Millis> SpeechInSync::shown() {
    // lag means something only while sound plays
    if (!drawnFor_ || !drawnWhileRunning_ || finishedAt_ || interrupted_) {
        return std::nullopt;
    }
    const core::Millis heard = audio_.heard();
    if (heard >= audioEnd_) {
        return std::nullopt;
    }
    const core::Millis lag = *drawnFor_ - heard;
    stats_.add(lag.count());
    lead_ = std::clamp(lead_ - 0.1 * lag, core::Millis(0), maxLead_);
    return lag;
}

}  // namespace rosto::playback
