#include "session_recording.hpp"

#include <algorithm>

namespace rosto::kiosk {

SessionRecording::SessionRecording(const std::filesystem::path& file, int screenWidth,
                                   int screenHeight, int sampleRate)
    : screenWidth_(screenWidth), recorder_(file, screenWidth, screenHeight, sampleRate) {}

void SessionRecording::advance(double t, const synth::Utterance* speaking, int playing,
                               std::optional<double> heardMs,
                               const std::function<void(std::vector<uint8_t>&)>& capture) {
    const int rate = recorder_.sampleRate();
    const long until = static_cast<long>(t * rate);
    if (playing != playing_) {
        playing_ = playing;
        utteranceStart_ = -1;
    }
    if (speaking != nullptr && heardMs && utteranceStart_ < 0) {
        utteranceStart_ = until - static_cast<long>(*heardMs * rate / 1000);
    }
    sound_.clear();
    for (long k = samples_; k < until; ++k) {
        const long i = k - utteranceStart_;
        const bool heard = speaking != nullptr && heardMs && utteranceStart_ >= 0 && i >= 0 &&
                           i < static_cast<long>(speaking->samples.size());
        sound_.push_back(heard ? speaking->samples[static_cast<size_t>(i)] : int16_t{0});
    }
    recorder_.addAudio(sound_.data(), sound_.size());
    samples_ = std::max(samples_, until);
    const long due = static_cast<long>(t * recorder_.fps()) + 1;
    if (frames_ < due) {
        capture(screen_);
        for (; frames_ < due; ++frames_) {
            recorder_.addFrame(screen_.data(), screenWidth_ * 4);
        }
    }
}

video_export::ExportReport SessionRecording::finish() {
    return recorder_.finish();
}

}  // namespace rosto::kiosk
