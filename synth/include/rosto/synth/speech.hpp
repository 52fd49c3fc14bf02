#pragma once

// What a speech source produces and the interface synth expects of it. Implementations live in
// tts_bridge (eSpeak NG, recorded WAV + phone timing); the rest of the product sees only this.

#include <cstdint>
#include <functional>
#include <stop_token>
#include <string>
#include <vector>

#include "rosto/core/log.hpp"
#include "rosto/synth/transcription.hpp"

namespace rosto::synth {

struct SpokenWord {
    size_t textOffset = 0;  // bytes into Utterance::text (for captions)
    size_t textLength = 0;  // bytes
    double startMs = 0;
};

struct Utterance {
    int sampleRate = 0;
    std::vector<int16_t> samples;  // mono PCM
    Transcription phones;          // IPA phones, back to back from 0, summing to the audio length
    std::vector<SpokenWord> words;
    std::string text;  // the text said, as written (before normalisation): captions show it

    double audioMs() const {
        return sampleRate > 0 ? 1000.0 * static_cast<double>(samples.size()) / sampleRate : 0;
    }
};

// Thrown when synthesis was stopped through the stop token.
struct SpeechCancelled : std::runtime_error {
    SpeechCancelled() : std::runtime_error("speech synthesis cancelled") {}
};

class SpeechSource {
  public:
    virtual ~SpeechSource() = default;
    // Throws InputError for text it cannot say ("nothing to say"), SpeechCancelled when `stop`
    // is requested before it finishes.
    virtual Utterance speak(const std::string& text, std::stop_token stop = {}) = 0;
};

}  // namespace rosto::synth
