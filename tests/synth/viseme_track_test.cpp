#include "rosto/synth/viseme_track.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rosto/core/error.hpp"
#include "rosto/synth/renderer.hpp"
#include "support/synthetic_base.hpp"
#include "synth/helpers.hpp"

namespace rosto::synth {
namespace {

using test::phonesOf;
using test::shippedTables;
using ::testing::HasSubstr;

std::string nameOf(VisemeId v) {
    return shippedTables().visemes()[v].name;
}

TEST(VisemeTrack, OneKeyPosePerPhoneAtItsMiddleWithRestAtTheBorders) {
    const auto t = parsePlainPhones("p 60\na 100\nu 40\n", "x");
    const auto track = buildVisemeTrack(t, shippedTables());
    ASSERT_EQ(track.keys.size(), 5u);
    EXPECT_DOUBLE_EQ(track.keys[0].timeMs, 0);
    EXPECT_EQ(nameOf(track.keys[0].viseme), "#");
    EXPECT_DOUBLE_EQ(track.keys[1].timeMs, 30);
    EXPECT_EQ(nameOf(track.keys[1].viseme), "p1");
    EXPECT_DOUBLE_EQ(track.keys[2].timeMs, 110);
    EXPECT_EQ(nameOf(track.keys[2].viseme), "a");
    EXPECT_DOUBLE_EQ(track.keys[3].timeMs, 180);
    EXPECT_EQ(nameOf(track.keys[3].viseme), "u");
    EXPECT_DOUBLE_EQ(track.keys[4].timeMs, 200);
    EXPECT_EQ(nameOf(track.keys[4].viseme), "#");
    EXPECT_DOUBLE_EQ(track.endMs, 200);
}

TEST(VisemeTrack, LongPauseHoldsRestShortPausePassesThroughIt) {
    const auto t = parsePlainPhones("a 100\n# 400\na 100\n# 100\na 100\n", "x");
    const auto track = buildVisemeTrack(t, shippedTables(), TrackOptions{80});
    std::vector<std::pair<double, std::string>> keys;
    for (const auto& k : track.keys) {
        keys.emplace_back(k.timeMs, nameOf(k.viseme));
    }
    const std::vector<std::pair<double, std::string>> expected = {
        {0, "#"},   {50, "a"},  {180, "#"}, {420, "#"},
        {550, "a"}, {650, "#"}, {750, "a"}, {800, "#"}};
    EXPECT_EQ(keys, expected);
}

TEST(VisemeTrack, KeyTimesNeverDecreaseWithZeroDurations) {
    const auto t = parsePlainPhones("f 60\ni 0\nl 0\nj 0\nʊ 50\n", "x");
    const auto track = buildVisemeTrack(t, shippedTables());
    for (size_t i = 1; i < track.keys.size(); ++i) {
        EXPECT_LE(track.keys[i - 1].timeMs, track.keys[i].timeMs);
    }
}

TEST(VisemeTrack, UnknownSymbolNamesFileLineAndAcceptedSymbols) {
    const auto t = parsePlainPhones("p 60\nQ 20\n", "speech.phones");
    try {
        buildVisemeTrack(t, shippedTables());
        FAIL();
    } catch (const core::InputError& e) {
        EXPECT_EQ(e.line(), 2);
        EXPECT_THAT(
            e.what(),
            HasSubstr("speech.phones:2: unknown phone symbol 'Q'; accepted (IPA): # p b m"));
        EXPECT_THAT(e.what(), HasSubstr(" ʎ "));
    }
}

TEST(VisemeTrack, EquivalentSpellingsGiveTheSameVisemes) {
    // precomposed vs decomposed nasal vowel, tie bar, ligature, stress mark, alias for pause
    EXPECT_EQ(test::visemesOf("t \xC4\xA9 t"), test::visemesOf("t i\xCC\x83 t"));
    EXPECT_EQ(test::visemesOf("t \xC4\xA9 t")[1], "i2");
    EXPECT_EQ(test::visemesOf("a t\xCD\xA1\xCA\x83 a"), test::visemesOf("a tʃ a"));
    EXPECT_EQ(test::visemesOf("a ʧ a"), test::visemesOf("a tʃ a"));
    EXPECT_EQ(test::visemesOf("p \xCB\x88u"), test::visemesOf("p u"));
    EXPECT_EQ(test::visemesOf("sil p a sp"), test::visemesOf("# p a #"));
}

TEST(VisemeTrack, SilenceIsRestAndStartsNewContext) {
    const auto rows = test::rowsOf("a # p a");
    EXPECT_EQ(rows[1].viseme, "#");
    EXPECT_EQ(rows[1].rule, "pause");
    EXPECT_EQ(rows[2].context, "#A");
}

}  // namespace
}  // namespace rosto::synth

namespace rosto::synth {
namespace {

TEST(InterruptedAt, KeepsThePoseAndReachesRestQuickly) {
    const auto& tables = test::shippedTables();
    const ImageBase base = test::makeSyntheticBase(tables, {120, 120, 20, 30, 80, 70});
    const auto t = parsePlainPhones("m 200\na 1600\n# 200\n", "x");
    const VisemeTrack track = buildVisemeTrack(t, tables);
    for (const double at : {150.0, 600.0, 990.0, 1500.0}) {
        const VisemeTrack cut = interruptedAt(track, at, tables.restViseme(), 120);
        const Pose before = poseAt(track, base, at);
        const Pose after = poseAt(cut, base, at);
        EXPECT_EQ(before.from, after.from) << at;
        EXPECT_EQ(before.to, after.to) << at;
        EXPECT_NEAR(before.blend, after.blend, 1e-9) << at;
        for (size_t i = 0; i < before.anchors.size(); ++i) {
            EXPECT_NEAR(before.anchors[i].y, after.anchors[i].y, 1e-9) << at;
        }
        EXPECT_LE(cut.endMs, at + 60 + 120 + 1e-9) << at;
        EXPECT_EQ(poseAt(cut, base, cut.endMs).to, tables.restViseme());
        EXPECT_EQ(poseAt(cut, base, cut.endMs + 50).from, tables.restViseme());
    }
    // after the end, nothing changes
    EXPECT_EQ(interruptedAt(track, 5000, tables.restViseme()).keys.size(), track.keys.size());
}

}  // namespace
}  // namespace rosto::synth
