#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "rosto/cli/cli.hpp"
#include "rosto/tts_bridge/wav.hpp"
#include "support/cli_run.hpp"
#include "support/pitch.hpp"
#include "support/synthetic_base.hpp"
#include "support/temp_dir.hpp"

namespace rosto::cli {
namespace {

using test::run;
using ::testing::HasSubstr;

std::vector<std::string> column(const std::string& table, size_t index, bool skipHeader) {
    std::vector<std::string> values;
    std::istringstream lines(table);
    std::string line;
    if (skipHeader) {
        std::getline(lines, line);
    }
    while (std::getline(lines, line)) {
        std::istringstream fields(line);
        std::string field;
        for (size_t i = 0; i <= index && std::getline(fields, field, '\t'); ++i) {
        }
        values.push_back(field);
    }
    return values;
}

TEST(CliPhones, PrintsThePlainFormatThatVisemesReadsBack) {
    const auto phones = run({"phones", "--text", "O filho foi ao mundial."});
    ASSERT_EQ(phones.status, 0) << phones.err;
    EXPECT_THAT(phones.out, HasSubstr("ʎ\t"));
    const auto fromFile = run({"visemes", "--phones", "-"}, phones.out);
    ASSERT_EQ(fromFile.status, 0) << fromFile.err;
    const auto fromText = run({"visemes", "--text", "O filho foi ao mundial."});
    ASSERT_EQ(fromText.status, 0) << fromText.err;
    EXPECT_EQ(column(fromFile.out, 3, true), column(fromText.out, 3, true));  // same visemes
    EXPECT_EQ(column(phones.out, 0, false), column(fromText.out, 2, true));   // same phones
}

TEST(CliSay, WritesAWavAndRefusesToOverwrite) {
    test::TempDir dir;
    const auto wav = (dir.path() / "bom-dia.wav").string();
    const auto r = run({"say", "Bom dia, tudo bem?", "--wav", wav});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto audio = tts_bridge::readWav(wav);
    EXPECT_EQ(audio.sampleRate, 22050);
    EXPECT_GT(audio.samples.size(), 22050u / 2);
    const auto again = run({"say", "Outra coisa", "--wav", wav});
    EXPECT_EQ(again.status, 2);
    EXPECT_THAT(again.err, HasSubstr("already exists; refusing to overwrite it"));
    EXPECT_EQ(tts_bridge::readWav(wav).samples.size(), audio.samples.size());  // untouched
    EXPECT_EQ(run({"say", "Outra coisa", "--wav", wav, "--force"}).status, 0);
}

TEST(CliSay, NothingToSayIsBadInput) {
    test::TempDir dir;
    const auto r = run({"say", "   ", "--wav", (dir.path() / "x.wav").string()});
    EXPECT_EQ(r.status, 2);
    EXPECT_THAT(r.err, HasSubstr("nothing to say"));
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "x.wav"));
    EXPECT_THAT(run({"say", "--wav", "x.wav"}).err, HasSubstr("give the text to say"));
}

TEST(CliNormalize, PrintsTheTextAsItWillBeRead) {
    const auto r = run({"normalize", "Seu voo LA3456 sai às 14h30 do dia 13/12/2026."});
    ASSERT_EQ(r.status, 0);
    EXPECT_EQ(r.out,
              "Seu voo ele á três quatro cinco seis sai às quatorze horas e trinta minutos do dia "
              "treze de "
              "dezembro de dois mil e vinte e seis.\n");
}

// The face and the voice go together: the built-in presenter (Ana) names a woman's voice in its
// manifest, and a base that names none speaks with the settings' voice.
TEST(CliSay, SpeaksWithThePresentersVoice) {
    test::TempDir dir;
    const std::string text = "Bom dia! Eu sou a Ana. Em que posso ajudar?";
    const auto ana = (dir.path() / "ana.wav").string();
    ASSERT_EQ(run({"say", text, "--wav", ana}).status, 0);
    const auto woman = tts_bridge::readWav(ana);
    const double f0 = test::medianF0(woman.samples, woman.sampleRate);
    EXPECT_GE(f0, 165);
    EXPECT_LE(f0, 255);

    const auto tables = synth::PhoneticTables::load(std::string(ROSTO_SOURCE_CONFIG_DIR) +
                                                    "/phonetics/pt-br.visemes");
    const auto plain = dir.path() / "plain-base";
    synth::saveImageBase(test::makeSyntheticBase(tables), tables, plain);
    const auto other = (dir.path() / "other.wav").string();
    ASSERT_EQ(run({"say", text, "--wav", other, "--base", plain.string()}).status, 0);
    const auto settings = tts_bridge::readWav(other);
    EXPECT_LT(test::medianF0(settings.samples, settings.sampleRate), 140);
}

}  // namespace
}  // namespace rosto::cli
