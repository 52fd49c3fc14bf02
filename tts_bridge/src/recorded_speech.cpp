#include "rosto/tts/recorded_speech.hpp"

#include <cmath>

#include "rosto/synth/error.hpp"
#include "rosto/synth/text.hpp"
#include "rosto/tts/wav.hpp"

namespace rosto::tts {

Utterance loadRecordedUtterance(const std::filesystem::path& wav, const Transcription& phones,
                                double tolerance) {
    PcmAudio audio = readWav(wav);
    Utterance u;
    u.sampleRate = audio.sampleRate;
    u.samples = std::move(audio.samples);
    u.phones = phones;
    const double audioMs = u.audioMs();
    const double phonesMs = phones.endMs();
    if (audioMs <= 0) {
        throw InputError(wav.string(), 0, "the WAV file has no samples");
    }
    const double difference = phonesMs - audioMs;
    if (std::abs(difference) > tolerance * audioMs) {
        throw InputError(
            phones.source, 0,
            "the phones last " + text::formatMs(phonesMs) + " ms but " + wav.string() + " lasts " +
                text::formatMs(audioMs) + " ms: " + text::formatMs(std::abs(difference)) + " ms (" +
                text::formatMs(std::round(std::abs(difference) / audioMs * 1000) / 10) + " %) " +
                (difference > 0 ? "longer" : "shorter") + ", more than the " +
                text::formatMs(tolerance * 100) +
                " % allowed; is this the timing of this recording?");
    }
    return u;
}

}  // namespace rosto::tts
