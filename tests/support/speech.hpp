#pragma once

// eSpeak NG speech with the repository's normaliser and default voice, as the product makes it.

#include <memory>
#include <string>

#include "rosto/espeak/espeak_speech.hpp"
#include "rosto/tts_bridge/normalize.hpp"

namespace rosto::test {

inline std::shared_ptr<const tts_bridge::Normalizer> normalizer() {
    static const auto n =
        std::make_shared<const tts_bridge::Normalizer>(tts_bridge::Normalizer::load(
            std::string(ROSTO_SOURCE_CONFIG_DIR) + "/speech/pt-br.normalizer"));
    return n;
}

inline espeak::EspeakSpeech speech(espeak::VoiceSettings settings = {},
                                   core::WarningSink warn = {}) {
    return espeak::EspeakSpeech(normalizer(), std::move(settings), std::move(warn));
}

}  // namespace rosto::test
