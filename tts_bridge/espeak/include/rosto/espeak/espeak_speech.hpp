#pragma once

#include <memory>
#include <string>

#include "rosto/espeak/espeak_phonemes.hpp"
#include "rosto/espeak/voice_settings.hpp"
#include "rosto/synth/speech.hpp"
#include "rosto/tts_bridge/normalize.hpp"

namespace rosto::espeak {

// Text → utterance with eSpeak NG in-process (plain text, never SSML). eSpeak keeps global state,
// so every instance shares one engine behind a lock; synthesis is sentence by sentence, so long
// text is never truncated and a stop request takes effect within one audio chunk. The text is
// normalised first by `normalizer` (numbers, money, codes in words).
class EspeakSpeech : public synth::SpeechSource {
  public:
    explicit EspeakSpeech(std::shared_ptr<const tts_bridge::Normalizer> normalizer,
                          VoiceSettings settings = {}, core::WarningSink warn = {},
                          PhonemeMapOptions mapping = {});
    synth::Utterance speak(const std::string& text, std::stop_token stop = {}) override;

  private:
    std::shared_ptr<const tts_bridge::Normalizer> normalizer_;
    VoiceSettings settings_;
    core::WarningSink warn_;
    PhonemeMapOptions mapping_;
};

// Removes what eSpeak cannot say (control characters, emoji, symbols outside speech) and
// reports it through `warn`. Exposed for tests.
std::string sanitizeForSpeech(const std::string& text, const core::WarningSink& warn);

// Splits text into sentences (and very long sentences at a blank), as (offset, length) in bytes.
std::vector<std::pair<size_t, size_t>> splitSentences(const std::string& text,
                                                      size_t maxBytes = 600);

}  // namespace rosto::espeak
