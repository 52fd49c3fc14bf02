// Video export speed: a 30 s text spoken and exported as 1280x720 H.264 + AAC, as a multiple of
// real time (target >= 4x on this machine class).

#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>

#include "rosto/espeak/espeak_speech.hpp"
#include "rosto/synth/image_base.hpp"
#include "rosto/synth/phonetic_tables.hpp"
#include "rosto/video_export/video_export.hpp"

namespace {

void BM_Export30sAt720p(benchmark::State& state) {
    const auto tables = rosto::synth::PhoneticTables::load(std::string(ROSTO_SOURCE_CONFIG_DIR) +
                                                           "/phonetics/pt-br.visemes");
    const rosto::synth::ImageBase base =
        rosto::synth::loadImageBase(ROSTO_BUILT_PRESENTER_DIR, tables);
    rosto::espeak::EspeakSpeech speech(
        std::make_shared<const rosto::tts_bridge::Normalizer>(rosto::tts_bridge::Normalizer::load(
            std::string(ROSTO_SOURCE_CONFIG_DIR) + "/speech/pt-br.normalizer")));
    const auto u = speech.speak(
        "Bom dia e bem-vindo ao nosso banco. Para consultar o seu saldo, toque na opção saldo. "
        "Para fazer um "
        "saque, toque na opção saque e escolha o valor. Para pagar uma conta, aproxime o código de "
        "barras do "
        "leitor, abaixo da tela. Se precisar de ajuda, um de nossos atendentes virá até você. O "
        "seu cartão e a "
        "sua senha são pessoais: nunca os entregue a outra pessoa. Para a sua segurança, esta "
        "sessão termina "
        "sozinha depois de dois minutos sem uso. Obrigado por usar os nossos serviços e tenha um "
        "ótimo dia.");
    const auto track = rosto::synth::buildVisemeTrack(u.phones, tables);
    const auto out = std::filesystem::temp_directory_path() / "rosto-bench-export.mp4";
    double seconds = 0;
    for (auto _ : state) {
        std::filesystem::remove(out);
        const auto start = std::chrono::steady_clock::now();
        rosto::video_export::ExportOptions options;
        options.width = 1280;
        options.height = 720;
        rosto::video_export::exportVideo(u, track, base, out, options);
        seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        state.SetIterationTime(seconds);
        // what a faster encoder setting costs: the same quality (crf) in more bytes
        state.counters["file_kb"] = static_cast<double>(std::filesystem::file_size(out)) / 1024;
    }
    std::filesystem::remove(out);
    state.counters["audio_s"] = u.audioMs() / 1000;
    state.counters["x_realtime"] = u.audioMs() / 1000 / seconds;
}
BENCHMARK(BM_Export30sAt720p)->UseManualTime()->Iterations(2)->Unit(benchmark::kSecond);

}  // namespace
