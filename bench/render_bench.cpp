// Renderer throughput on one core: the mouth region alone (what a GPU-compositing caller asks
// for), the full composited frame, and a plain memcpy of as many output bytes for scale.
// Base: the built-in presenter made by the build (600x800 face, 248x250 crop, 38 anchors); the
// synthetic 720x960 / 320x280 base when it has not been built. BM_MouthRegionAnchors/N: the same
// with N anchors (its first N, or midpoints added between them), for the cost of more anchors.

#include <benchmark/benchmark.h>

#include <cstring>

#include "rosto/synth/expression.hpp"
#include "rosto/synth/gaze.hpp"
#include "rosto/synth/head_motion.hpp"
#include "rosto/synth/image_base.hpp"
#include "rosto/synth/rbf_warp.hpp"
#include "rosto/synth/renderer.hpp"
#include "support/synthetic_base.hpp"

namespace {

using namespace rosto;

const synth::PhoneticTables& tables() {
    static const synth::PhoneticTables t = synth::PhoneticTables::load(
        std::string(ROSTO_SOURCE_CONFIG_DIR) + "/phonetics/pt-br.visemes");
    return t;
}

const synth::ImageBase& base() {
    static const synth::ImageBase b = [] {
        std::error_code ec;
        if (std::filesystem::exists(std::string(ROSTO_BUILT_PRESENTER_DIR) + "/manifest.txt", ec)) {
            return synth::loadImageBase(ROSTO_BUILT_PRESENTER_DIR, tables());
        }
        return test::makeSyntheticBase(tables());
    }();
    return b;
}

// The base with n anchors: its first n, or more by adding midpoints of consecutive anchors in
// every key image (correspondences as consistent as the anchors themselves).
synth::ImageBase withAnchors(size_t n) {
    synth::ImageBase b = base();
    for (auto& m : b.mouths) {
        std::vector<synth::Point2> a = m.anchors;
        for (size_t i = 0; a.size() < n; ++i) {
            const synth::Point2 p = m.anchors[i % m.anchors.size()];
            const synth::Point2 q = m.anchors[(i + 1) % m.anchors.size()];
            a.push_back(
                {(p.x + q.x) / 2 + static_cast<double>(i / m.anchors.size()), (p.y + q.y) / 2});
        }
        a.resize(n);
        m.anchors = a;
    }
    b.anchorNames.resize(n, "extra");
    return b;
}

// A sentence's worth of poses, most of them between two different key images (two warps).
std::vector<synth::Pose> poses(const synth::ImageBase& on = base()) {
    synth::Transcription t;
    t.source = "bench";
    double clock = 0;
    for (const char* p :
         {"p", "a", "ɾ", "t", "i", "d", "ʊ", "t", "ɾ", "a", "b", "a", "ʎ", "i", "s", "t", "ɐ"}) {
        t.phones.push_back({p, clock, 80, 0});
        clock += 80;
    }
    const synth::VisemeTrack track = synth::buildVisemeTrack(t, tables());
    std::vector<synth::Pose> out;
    for (double ms = 0; ms < track.endMs; ms += 1000.0 / 30) {
        out.push_back(synth::poseAt(track, on, ms));
    }
    return out;
}

enum class Output { Mouth, Frame };

// Renders the sentence's poses round and round; items = frames.
void renderLoop(benchmark::State& state, synth::Renderer& renderer,
                const std::vector<synth::Pose>& all, Output output) {
    synth::RgbaImage out;
    size_t i = 0;
    for (auto _ : state) {
        if (output == Output::Mouth) {
            renderer.renderMouth(all[i++ % all.size()], out);
        } else {
            renderer.renderFrame(all[i++ % all.size()], out);
        }
        benchmark::DoNotOptimize(out.pixels.data());
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
    state.counters["pixels"] = static_cast<double>(out.width) * out.height;
}

void BM_MouthRegion(benchmark::State& state) {
    synth::Renderer renderer(base());
    renderLoop(state, renderer, poses(), Output::Mouth);
}
BENCHMARK(BM_MouthRegion);

void BM_MouthRegionAnchors(benchmark::State& state) {
    const synth::ImageBase b = withAnchors(static_cast<size_t>(state.range(0)));
    synth::Renderer renderer(b);
    renderLoop(state, renderer, poses(b), Output::Mouth);
}
BENCHMARK(BM_MouthRegionAnchors)->Arg(13)->Arg(26)->Arg(60);

// The fit alone, with N anchors: the frame's two warps onto its key images, solved from the
// in-between anchors (the part of a frame that grows with the anchors as n³); items = fits.
void BM_WarpFit(benchmark::State& state) {
    const synth::ImageBase b = withAnchors(static_cast<size_t>(state.range(0)));
    const std::vector<synth::Pose> all = poses(b);
    size_t i = 0;
    for (auto _ : state) {
        const synth::Pose& pose = all[i++ % all.size()];
        auto warps = synth::RbfWarpSet::fit(
            pose.anchors, {&b.mouths[pose.from].anchors, &b.mouths[pose.to].anchors});
        benchmark::DoNotOptimize(warps);
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_WarpFit)->Arg(13)->Arg(60);

// The full frame on each instruction-set path: 0 scalar, 1 SSE2, 2 AVX2 (the default is the
// widest).
void BM_FullFramePath(benchmark::State& state) {
    const auto simd = static_cast<synth::Simd>(state.range(0));
    if (!synth::simdSupported(simd)) {
        state.SkipWithError((std::string("no ") + synth::simdName(simd) + " path here").c_str());
        return;
    }
    synth::Renderer renderer(base(), simd);
    renderLoop(state, renderer, poses(), Output::Frame);
    state.SetLabel(synth::simdName(simd));
}
BENCHMARK(BM_FullFramePath)->Arg(0)->Arg(1)->Arg(2);

void BM_FullFrame(benchmark::State& state) {
    synth::Renderer renderer(base());
    renderLoop(state, renderer, poses(), Output::Frame);
}
BENCHMARK(BM_FullFrame);

// The full frame with the head moved (a pose near the bounds, different each frame): what the
// export does per frame, and the head's warp alone, what the kiosk adds to its mouth region.
void BM_FullFrameHeadMoved(benchmark::State& state) {
    synth::Renderer renderer(base());
    const std::vector<synth::Pose> all = poses();
    const synth::HeadFrame frame = synth::headFrameOf(base());
    synth::RgbaImage still, out;
    size_t i = 0;
    for (auto _ : state) {
        renderer.renderFrame(all[i % all.size()], still);
        synth::moveHead(
            still, synth::HeadPose{1.5 - 0.01 * static_cast<double>(i % 50), 0.01, -0.008, 1.005},
            frame, out);
        ++i;
        benchmark::DoNotOptimize(out.pixels.data());
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_FullFrameHeadMoved);

void BM_MoveHead(benchmark::State& state) {
    synth::Renderer renderer(base());
    const synth::HeadFrame frame = synth::headFrameOf(base());
    synth::RgbaImage still, out;
    renderer.renderFrame(poses().front(), still);
    size_t i = 0;
    for (auto _ : state) {
        synth::moveHead(
            still, synth::HeadPose{1.5 - 0.01 * static_cast<double>(i++ % 50), 0.01, -0.008, 1.005},
            frame, out);
        benchmark::DoNotOptimize(out.pixels.data());
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
    state.counters["pixels"] = static_cast<double>(out.width) * out.height;
}
BENCHMARK(BM_MoveHead);

// A smile laid on a full frame (the kiosk and the export do it before the head moves).
void BM_Expression(benchmark::State& state) {
    synth::Renderer renderer(base());
    const synth::Pose pose = poses().front();
    const synth::FaceFeatures features = synth::featuresOf(base(), pose.anchors);
    synth::RgbaImage frame, out;
    renderer.renderFrame(pose, frame);
    for (auto _ : state) {
        synth::applyExpression(frame, {1, 0.3, 0}, features, out);
        benchmark::DoNotOptimize(out.pixels.data());
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_Expression);

// The eyes turned to a glance on a full frame, in place (the kiosk and the export do it after
// the mouth is laid on); and the eye map made once per base.
void BM_TurnEyes(benchmark::State& state) {
    synth::Renderer renderer(base());
    const synth::EyeMap eyes = synth::EyeMap::of(base());
    synth::RgbaImage frame;
    renderer.renderFrame(poses().front(), frame);
    for (auto _ : state) {
        eyes.turn(frame, {0.1, 0.04});
        benchmark::DoNotOptimize(frame.pixels.data());
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_TurnEyes);

void BM_EyeMap(benchmark::State& state) {
    for (auto _ : state) {
        benchmark::DoNotOptimize(synth::EyeMap::of(base()).openings().size());
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_EyeMap);

// memcpy of the same number of RGBA output pixels: arg 0 = mouth region, arg 1 = full frame.
void BM_CopyBaseline(benchmark::State& state) {
    const size_t pixels = state.range(0) == 0
                              ? static_cast<size_t>(base().cropWidth()) * base().cropHeight()
                              : static_cast<size_t>(base().face.width) * base().face.height;
    std::vector<uint8_t> src(pixels * 4, 7);
    std::vector<uint8_t> dst(pixels * 4);
    for (auto _ : state) {
        std::memcpy(dst.data(), src.data(), src.size());
        benchmark::DoNotOptimize(dst.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
    state.counters["pixels"] = static_cast<double>(pixels);
}
BENCHMARK(BM_CopyBaseline)->Arg(0)->Arg(1);

void BM_LoadedBaseBytes(benchmark::State& state) {
    for (auto _ : state) {
        benchmark::DoNotOptimize(base().memoryBytes());
    }
    state.counters["MB"] = static_cast<double>(base().memoryBytes()) / (1024 * 1024);
}
BENCHMARK(BM_LoadedBaseBytes);

}  // namespace

BENCHMARK_MAIN();
