// The fidelity figure: the renderer's in-between frames against the presenter's true in-between.

#include "rosto/presenter/fidelity.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rosto/synth/png_io.hpp"
#include "support/tables.hpp"
#include "support/temp_dir.hpp"

namespace rosto::presenter {
namespace {

using ::testing::MatchesRegex;

const std::vector<Posture>& postures() {
    static const auto p = loadPostures(
        std::string(ROSTO_SOURCE_CONFIG_DIR) + "/presenter/postures.txt", test::shippedTables());
    return p;
}

std::vector<VisemePair> somePairs() {
    const auto& t = test::shippedTables();
    const auto id = [&](const char* name) { return *t.findViseme(name); };
    return {{id("p1"), id("a")}, {id("a"), id("p1")}, {id("f1"), id("u")}, {id("i1"), id("o")}};
}

// At the key poses the frame is the key image (only the mask's fade band, where the base face
// shows through, can differ); half-way it is the hardest; the line and the sheet say so.
TEST(Fidelity, KeysAreNearlyExactAndHalfWayIsTheHardest) {
    const auto& tables = test::shippedTables();
    const PresenterSize half{0.5};
    const synth::ImageBase base = makePresenter(tables, postures(), half);
    const FidelityReport keys =
        measureFidelity(tables, postures(), base, half, {0.0}, 4, somePairs());
    const FidelityReport middle =
        measureFidelity(tables, postures(), base, half, {0.25, 0.5, 0.75}, 4, somePairs());
    EXPECT_EQ(keys.pairs, 4);
    EXPECT_GT(keys.meanPsnrDb, 30);
    EXPECT_LT(middle.meanPsnrDb, keys.meanPsnrDb - 3);
    ASSERT_EQ(middle.worst.size(), 4u);
    EXPECT_LE(middle.worst[0].psnrDb, middle.worst[3].psnrDb) << "worst first";
    // decibels of pixel error as PSNR counts them (10 log10 of peak^2 / MSE): an in-between of
    // this presenter is some 10 to 40 dB from its truth, not the 99 of identical pixels
    EXPECT_GT(middle.meanPsnrDb, 10);
    EXPECT_LT(middle.meanPsnrDb, 45);
    // each pair is kept at its worst position: no position alone measures it worse
    for (const FidelitySample& w : middle.worst) {
        for (const double s : {0.25, 0.5, 0.75}) {
            const FidelityReport one =
                measureFidelity(tables, postures(), base, half, {s}, 1, {{w.from, w.to}});
            EXPECT_GE(one.meanPsnrDb, w.psnrDb - 1e-9) << w.from << ">" << w.to << " at " << s;
        }
    }
    EXPECT_THAT(fidelityLine(middle, tables),
                MatchesRegex("fidelity: pairs=4 s=0.25,0.5,0.75 mean_psnr_db=[0-9.]+ "
                             "worst_psnr_db=[0-9.]+ worst_pair=[^>]+>[^ ]+"));
    test::TempDir dir;
    writeFidelitySheet(middle, tables, postures(), base, half, dir.path() / "worst.png");
    const synth::RgbaImage sheet = synth::readPngRgba(dir.path() / "worst.png");
    EXPECT_EQ(sheet.width, 3 * 124 + 40);  // three half-size crops and the labels
}

}  // namespace
}  // namespace rosto::presenter
