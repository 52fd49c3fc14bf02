#include "rosto/tts_bridge/recorded_speech.hpp"

#include <cmath>

#include "rosto/core/error.hpp"
#include "rosto/core/text.hpp"
#include "rosto/tts_bridge/wav.hpp"

namespace rosto::tts_bridge {

synth::Utterance loadRecordedUtterance(const std::filesystem::path& wav,
                                       const synth::Transcription& phones, double tolerance) {
    PcmAudio audio = readWav(wav);
    synth::Utterance u;
    u.sampleRate = audio.sampleRate;
    u.samples = std::move(audio.samples);
    u.phones = phones;
    const double audioMs = u.audioMs();
    const double phonesMs = phones.endMs();
    if (audioMs <= 0) {
        throw core::InputError(wav.string(), 0, "the WAV file has no samples");
    }
    const double difference = phonesMs - audioMs;
    if (std::abs(difference) > tolerance * audioMs) {
        throw core::InputError(
            phones.source, 0,
            "the phones last " + core::text::formatMs(phonesMs) + " ms but " + wav.string() +
                " lasts " + core::text::formatMs(audioMs) +
                " ms: " + core::text::formatMs(std::abs(difference)) + " ms (" +
                core::text::formatMs(std::round(std::abs(difference) / audioMs * 1000) / 10) +
                " %) " + (difference > 0 ? "longer" : "shorter") + ", more than the " +
                core::text::formatMs(tolerance * 100) +
                " % allowed; is this the timing of this recording?");
    }
    return u;
}

}  // namespace rosto::tts_bridge
