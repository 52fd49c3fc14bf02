// Text → complete utterance (normalisation, eSpeak NG synthesis, phone mapping) for a 12-word
// kiosk sentence. Target: <= 20 ms on this machine class.

#include <benchmark/benchmark.h>

#include "rosto/espeak/espeak_speech.hpp"
#include "rosto/tts_bridge/normalize.hpp"

namespace {

void BM_TextToUtterance(benchmark::State& state) {
    rosto::espeak::EspeakSpeech speech(
        std::make_shared<const rosto::tts_bridge::Normalizer>(rosto::tts_bridge::Normalizer::load(
            std::string(ROSTO_SOURCE_CONFIG_DIR) + "/speech/pt-br.normalizer")));
    const std::string text =
        "Bom dia, o seu voo para Recife sai às 14h30 do portão 12.";  // 12 words as written
    speech.speak(text);  // engine start-up is paid once per process, not per sentence
    double audioMs = 0;
    for (auto _ : state) {
        const auto u = speech.speak(text);
        audioMs = u.audioMs();
        benchmark::DoNotOptimize(u.samples.data());
    }
    state.counters["audio_ms"] = audioMs;
}
BENCHMARK(BM_TextToUtterance)->Unit(benchmark::kMillisecond);

void BM_Normalize(benchmark::State& state) {
    const std::string text =
        "Total: R$ 1.234,56 em 3 parcelas, vencimento 13/12/2026, localizador XK7P2Q.";
    const auto normalizer = rosto::tts_bridge::Normalizer::load(
        std::string(ROSTO_SOURCE_CONFIG_DIR) + "/speech/pt-br.normalizer");
    for (auto _ : state) {
        benchmark::DoNotOptimize(normalizer.normalize(text));
    }
}
BENCHMARK(BM_Normalize)->Unit(benchmark::kMicrosecond);

}  // namespace
