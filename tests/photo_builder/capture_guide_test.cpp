// The capture guide: every example, spoken by eSpeak NG and run through the phonetic tables,
// gives the viseme it is the example for, so the spokesperson's photo is the right one.

#include "rosto/photo_builder/capture_guide.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "rosto/core/error.hpp"
#include "rosto/synth/viseme_track.hpp"
#include "support/speech.hpp"
#include "support/tables.hpp"
#include "support/temp_dir.hpp"

namespace rosto::photo_builder {
namespace {

using ::testing::HasSubstr;

const synth::PhoneticTables& tables() {
    return test::shippedTables();
}

const std::filesystem::path kWords =
    std::filesystem::path(ROSTO_SOURCE_CONFIG_DIR) / "presenter/capture-words.tsv";

TEST(CaptureGuide, ThirtyFourStepsInCanonicalOrder) {
    const auto steps = captureGuide(tables(), kWords);
    ASSERT_EQ(steps.size(), 34u);
    for (size_t i = 0; i < steps.size(); ++i) {
        EXPECT_EQ(steps[i].index, static_cast<int>(i) + 1);
        EXPECT_FALSE(steps[i].word.empty()) << steps[i].viseme;
        EXPECT_FALSE(steps[i].hold.empty()) << steps[i].viseme;
    }
    EXPECT_EQ(steps[1].viseme, "p1");
    EXPECT_THAT(steps[1].hold, HasSubstr("o p de '"));
}

TEST(CaptureGuide, EachExampleSpokenGivesItsViseme) {
    auto speech = test::speech();
    for (const auto& step : captureGuide(tables(), kWords)) {
        if (step.viseme == "#") {
            continue;
        }
        const synth::VisemeId wanted = *tables().findViseme(step.viseme);
        const synth::VisemeTrack track =
            synth::buildVisemeTrack(speech.speak(step.word).phones, tables());
        bool found = false;
        std::string got;
        for (const auto& p : track.phones) {
            found = found || p.viseme == wanted;
            got += tables().visemes()[static_cast<size_t>(p.viseme)].name + " ";
        }
        EXPECT_TRUE(found) << "'" << step.word << "' for <" << step.viseme << "> gives " << got;
    }
}

TEST(CaptureGuide, AMalformedWordListIsNamedWithItsLine) {
    test::TempDir dir;
    const auto file = dir.path() / "palavras.tsv";
    std::ofstream(file) << "; comentário\na\tpá\to a aberto\n";
    try {
        captureGuide(tables(), file);
        FAIL() << "a list without most vowels was taken";
    } catch (const core::InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("palavras.tsv"));
        EXPECT_THAT(e.what(), HasSubstr("no word for the viseme '#'"));
    }
    std::ofstream(file) << "a pá sem tabulações\n";
    EXPECT_THROW(captureGuide(tables(), file), core::InputError);
    std::ofstream(file) << "zz\tzz\tzz\n";
    try {
        captureGuide(tables(), file);
        FAIL();
    } catch (const core::InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("palavras.tsv:1"));
        EXPECT_THAT(e.what(), HasSubstr("no viseme named 'zz'"));
    }
}

TEST(CaptureGuide, TheTextAndThePageCarryEveryStep) {
    const auto steps = captureGuide(tables(), kWords);
    const std::string text = captureGuideText(steps);
    EXPECT_THAT(text, HasSubstr("34.jpg\to\tavô"));
    synth::ImageBase example;
    example.mouths.resize(34);
    for (auto& m : example.mouths) {
        m.image = synth::RgbaImage(4, 4);
    }
    const std::string html = captureGuideHtml(steps, example);
    size_t images = 0;
    for (size_t at = html.find("data:image/png;base64,"); at != std::string::npos;
         at = html.find("data:image/png;base64,", at + 1)) {
        ++images;
    }
    EXPECT_EQ(images, 34u);
    EXPECT_THAT(html, HasSubstr("<html lang=\"pt-BR\">"));
    EXPECT_THAT(html, HasSubstr("&lt;ʃ2&gt;"));
}

}  // namespace
}  // namespace rosto::photo_builder
