#include "playing_speech.hpp"

#include "rosto/dialogue/secret.hpp"

namespace rosto::kiosk {

void PlayingSpeech::start(std::shared_ptr<const synth::Utterance> u, synth::VisemeTrack track,
                          core::Seconds decided, std::string text, bool personal,
                          std::string screen) {
    utterance_ = std::move(u);
    sync_.start(*utterance_, std::move(track));
    decidedAt_ = decided;
    heardAllTaken_ = false;
    promptHeardTaken_ = text.empty();
    firstFrameTaken_ = false;
    firstFrame_ = core::Millis(0);
    screen_ = std::move(screen);
    said_ = std::move(text);
    personal_ = personal;
    ++count_;
}

bool PlayingSpeech::takeHeardAll() {
    if (heardAllTaken_ || !heardAll()) {
        return false;
    }
    heardAllTaken_ = true;
    return true;
}

std::optional<core::Seconds> PlayingSpeech::takePromptHeard() {
    if (promptHeardTaken_ || !heardAll()) {
        return std::nullopt;
    }
    promptHeardTaken_ = true;
    return decidedAt_;
}

std::optional<core::Millis> PlayingSpeech::takeFirstFrame(core::Seconds shown) {
    if (firstFrameTaken_ || !utterance_) {
        return std::nullopt;
    }
    firstFrameTaken_ = true;
    firstFrame_ = shown - decidedAt_;
    return firstFrame_;
}

void PlayingSpeech::forgetPersonal() {
    if (!personal_) {
        return;
    }
    dialogue::wipe(said_);
    personal_ = false;
    if (heardAll()) {
        utterance_.reset();
    }
}

}  // namespace rosto::kiosk
