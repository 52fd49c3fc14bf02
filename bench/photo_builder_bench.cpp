// Building an image base from a 35-photo session (base face + 34 visemes) made from the shared
// test portrait: at its own size (400x400 PNG), and scaled up to a phone's 12-megapixel JPEG
// (3024x4032), where reading, detection and reduction dominate; on one thread and on one per
// core. The landmark model is loaded
// once, outside the timing (about a second, once per build).

#include <benchmark/benchmark.h>

#include <fstream>
#include <map>

#include "rosto/photo_builder/base_builder.hpp"
#include "rosto/synth/png_io.hpp"
#include "rosto/ui/photo.hpp"
#include "support/photo_session.hpp"
#include "support/tables.hpp"
#include "support/temp_dir.hpp"

namespace {

using namespace rosto;

const synth::PhoneticTables& tables() {
    return test::shippedTables();
}

const photo_builder::LandmarkDetector& detector() {
    static const photo_builder::LandmarkDetector d;
    return d;
}

// The image scaled by `k` (bilinear), then padded at the top and bottom to `height`.
synth::RgbaImage phoneSized(const synth::RgbaImage& image, double k, int height) {
    const int w = static_cast<int>(image.width * k);
    synth::RgbaImage out(w, height);
    const int top = (height - static_cast<int>(image.height * k)) / 2;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < w; ++x) {
            synth::sampleBilinear(image, {x / k, (y - top) / k}, out.at(x, y));
        }
    }
    return out;
}

// The session folder for photos of `side` pixels wide (0: the portrait's own size).
const std::filesystem::path& session(int side) {
    static test::TempDir dir;
    static std::map<int, std::filesystem::path> made;
    if (const auto it = made.find(side); it != made.end()) {
        return it->second;
    }
    const synth::RgbaImage portrait = ui::loadPhoto(test::testFace("luciano.png")).image;
    const auto points = detector().detect(portrait).at(0).points;
    const synth::ImageBase shapes = synth::loadImageBase(ROSTO_BUILT_PRESENTER_DIR, tables());
    const auto folder = dir.path() / std::to_string(side);
    test::writeSession(portrait, points, shapes, tables(), folder);
    if (side > 0) {  // every photo as a phone's JPEG
        const double k = static_cast<double>(side) / portrait.width;
        for (const auto& entry : std::filesystem::directory_iterator(folder)) {
            const auto big = phoneSized(synth::readPngRgba(entry.path()), k, side * 4 / 3);
            std::filesystem::remove(entry.path());
            auto jpeg = entry.path();
            std::ofstream(jpeg.replace_extension(".jpg"), std::ios::binary)
                << ui::encodeJpeg(big, 90);
        }
    }
    return made[side] = folder;
}

void BM_BuildBase(benchmark::State& state) {
    const auto& folder = session(static_cast<int>(state.range(0)));
    const synth::ImageBase shapes = synth::loadImageBase(ROSTO_BUILT_PRESENTER_DIR, tables());
    photo_builder::BuildOptions options;
    options.consent = "benchmark";
    options.expectedShapes = &shapes;
    options.threads = static_cast<unsigned>(state.range(1));
    for (auto _ : state) {
        const auto result = photo_builder::buildBase(photo_builder::readSession(folder, tables()),
                                                     options, detector(), tables());
        if (result.report.failed()) {
            state.SkipWithError(photo_builder::reportText(result.report).c_str());
            return;
        }
        benchmark::DoNotOptimize(result.base.mouths.data());
    }
    state.counters["photos"] = 35;
}
// Args: photo width (0: 400, the portrait's own), threads (0: one per core, at most four).
BENCHMARK(BM_BuildBase)
    ->Args({0, 1})
    ->Args({0, 0})
    ->Args({3024, 1})
    ->Args({3024, 0})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace
