#pragma once

// The utterance the attendant is saying, or said last: what it says and at which screen, when
// its reply was decided and when its first frame reached the screen. Whether it has all been
// heard is asked of the SpeechInSync that plays it, never kept beside it.

#include <memory>
#include <optional>
#include <string>

#include "rosto/core/clock.hpp"
#include "rosto/playback/speech_in_sync.hpp"
#include "rosto/synth/speech.hpp"
#include "rosto/synth/viseme_track.hpp"

namespace rosto::kiosk {

class PlayingSpeech {
  public:
    // `sync` plays every utterance and must outlive this.
    explicit PlayingSpeech(playback::SpeechInSync& sync) : sync_(sync) {}

    // `u` starts on the audio clock now, its mouth along `track`. `text` is what it says (empty
    // for a tone, which starts no timer of the dialogue's); `personal`: a customer's value is
    // in it; `screen` names the screen it is said at, for the journal.
    void start(std::shared_ptr<const synth::Utterance> u, synth::VisemeTrack track,
               core::Seconds decided, std::string text, bool personal, std::string screen);

    // The utterance played last; nullptr before the first and once a personal one is forgotten.
    const synth::Utterance* utterance() const { return utterance_.get(); }
    bool speakingNow() const { return utterance_ && !sync_.heardAll(); }
    bool heardAll() const { return utterance_ && sync_.heardAll(); }

    // True once per utterance, the first time it is found heard to its end: it is counted and
    // its record written then.
    bool takeHeardAll();
    // Once per prompt heard to its end: when its reply was decided (the timers it started run
    // from now on).
    std::optional<core::Seconds> takePromptHeard();
    // Its first frame is on the screen at `shown`: the time from the decision, given once.
    std::optional<core::Millis> takeFirstFrame(core::Seconds shown);

    // The customer has gone: the words that said their values back are wiped, and a sound that
    // carries them is dropped once it has been heard.
    void forgetPersonal();

    const std::string& said() const { return said_; }
    const std::string& screen() const { return screen_; }
    core::Millis firstFrame() const { return firstFrame_; }
    int count() const { return count_; }

  private:
    playback::SpeechInSync& sync_;
    std::shared_ptr<const synth::Utterance> utterance_;
    core::Seconds decidedAt_{0};
    bool heardAllTaken_ = true;
    bool promptHeardTaken_ = true;
    bool firstFrameTaken_ = true;
    core::Millis firstFrame_{0};
    std::string screen_;
    std::string said_;
    bool personal_ = false;
    int count_ = 0;
};

}  // namespace rosto::kiosk
