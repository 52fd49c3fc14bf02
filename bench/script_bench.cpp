// The largest scripts allowed, loaded and checked as check-script, rosto dialogue and the kiosk
// do (docs/dialogue-scripts.md, "Limits"). Target: under 1 s and 100 MB each.

#include <benchmark/benchmark.h>

#include <fstream>

#include "rosto/dialogue/script.hpp"
#include "support/largest_scripts.hpp"
#include "support/temp_dir.hpp"

namespace {

void checkScript(benchmark::State& state, const std::string& yaml) {
    const rosto::test::TempDir dir;
    std::ofstream(dir.path() / "roteiro.yaml") << yaml;
    size_t nodes = 0;
    for (auto _ : state) {
        const auto result = rosto::dialogue::loadScript(dir.path() / "roteiro.yaml");
        nodes = result.ok() ? result.script->nodes.size() : 0;
    }
    state.counters["bytes"] = static_cast<double>(yaml.size());
    state.counters["nodes"] = static_cast<double>(nodes);
}

void BM_CheckLargestScript_ManySlots(benchmark::State& state) {
    checkScript(state, rosto::test::manySlotsScript());
}
BENCHMARK(BM_CheckLargestScript_ManySlots)->Unit(benchmark::kMillisecond);

void BM_CheckLargestScript_AskChain(benchmark::State& state) {
    checkScript(state, rosto::test::longAskChainScript());
}
BENCHMARK(BM_CheckLargestScript_AskChain)->Unit(benchmark::kMillisecond);

}  // namespace
