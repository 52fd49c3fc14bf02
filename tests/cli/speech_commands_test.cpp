#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <iostream>
#include <regex>
#include <sstream>

#include "rosto/cli/cli.hpp"
#include "rosto/tts_bridge/wav.hpp"
#include "support/cli_run.hpp"
#include "support/paced_audio.hpp"
#include "support/pitch.hpp"
#include "support/quiet_audio.hpp"
#include "support/synthetic_base.hpp"
#include "support/temp_dir.hpp"

namespace rosto::cli {
namespace {

using test::run;
using ::testing::HasSubstr;
using ::testing::Not;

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

// With no sound card the player keeps time on the wall clock: the face is shown for as long
// as the speech lasts and the A/V statistics are printed.
TEST(CliSay, PlayPrintsTheAvOffsetOfTheFramesShown) {
    test::TempDir dir;
    test::useNoSoundCard(dir);
    const auto r = run({"say", "Olá, bom dia!", "--play"});
    ASSERT_EQ(r.status, 0) << r.err;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(
        r.out, m,
        std::regex(
            "A/V offset \\(audio lag\\) over ([0-9]+) frames at 60 Hz: mean [-+][0-9.]+ ms, "
            "worst [-+][0-9.]+ ms \\(range [-+][0-9.]+ \\.\\. [-+][0-9.]+\\); ATSC IS-191 "
            "window -15/\\+45 ms: (within|OUTSIDE); clock: wall clock \\(no audio device\\)")))
        << r.out;
    EXPECT_GT(std::stoi(m[1]), 30);  // about a second of speech at 60 Hz
    EXPECT_THAT(r.err, HasSubstr("going on against the wall clock, without sound"));
}

// On the paced device (a PulseAudio null sink) the speech is heard on the audio clock, as on a
// terminal, to its end, within ATSC's window.
TEST(CliSay, PlayOnThePacedDeviceIsInSyncOnTheAudioClock) {
    test::TempDir dir;
    ROSTO_PACED_DEVICE(sink, dir);
    const auto r = run({"say", "Olá, bom dia! Em que posso ajudar?", "--play"});
    ASSERT_EQ(r.status, 0) << r.err;
    std::cout << r.out;  // the figures, for whoever reads the test's log
    // The mean lag, on the device's clock: a frame shown late on a loaded machine moves the worst
    // frame (the window's verdict, printed), not the mean of a hundred.
    std::smatch m;
    ASSERT_TRUE(std::regex_search(
        r.out, m,
        std::regex(
            "over ([0-9]+) frames at 60 Hz: mean ([-+][0-9.]+) ms, .*; clock: audio device")))
        << r.out;
    EXPECT_GT(std::stoi(m[1]), 90) << "about two seconds of speech at 60 Hz";
    EXPECT_GT(std::stod(m[2]), -15) << r.out;
    EXPECT_LT(std::stod(m[2]), 45) << r.out;
    EXPECT_THAT(r.err, Not(HasSubstr("audio:"))) << "the player warned";
}

TEST(CliSay, BargeInStopsTheAudioWhereAsked) {
    test::TempDir dir;
    test::useNoSoundCard(dir);
    const auto r =
        run({"say", "Olá, bom dia! Em que posso ajudar?", "--play", "--barge-in-at", "400"});
    ASSERT_EQ(r.status, 0) << r.err;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(
        r.out, m, std::regex("barge-in at 400 ms: audio stopped at ([0-9.]+) ms\n")))
        << r.out;
    EXPECT_NEAR(std::stod(m[1]), 400, 60);
    EXPECT_THAT(run({"say", "Olá", "--barge-in-at", "-3", "--play"}).status, kExitBadInput);
}

// The bar is drawn only on a terminal and only for work long enough to need one.
TEST(CliSay, AnExportDrawsAProgressBarOnATerminal) {
    test::TempDir dir;
    const std::string text = "Bom dia! O seu voo para Recife sai às nove horas, do portão doze.";
    const auto exportTo = [&](const std::string& name, bool terminal) {
        std::istringstream in;
        std::ostringstream out;
        std::ostringstream err;
        const int status =
            runCli({"say", text, "--out", (dir.path() / name).string()}, in, out, err, terminal);
        EXPECT_EQ(status, 0) << err.str();
        return err.str();
    };
    const std::string bar = exportTo("a.mp4", true);
    // each redraw: a carriage return, 30 cells filled in proportion, the percentage
    const std::regex redraw("\\r  exporting \\[(#*)(\\.*)\\] +([0-9]+)%");
    int redraws = 0;
    int last = -1;
    for (auto it = std::sregex_iterator(bar.begin(), bar.end(), redraw);
         it != std::sregex_iterator(); ++it, ++redraws) {
        const int percent = std::stoi((*it)[3]);
        EXPECT_EQ((*it)[1].length() + (*it)[2].length(), 30u);
        EXPECT_EQ(static_cast<int>((*it)[1].length()), percent * 30 / 100);
        EXPECT_GT(percent, last);  // forward only
        last = percent;
    }
    EXPECT_GT(redraws, 20);
    EXPECT_EQ(last, 100);
    EXPECT_THAT(bar, testing::EndsWith("100%\n"));
    EXPECT_EQ(exportTo("b.mp4", false), "");  // not a terminal: nothing drawn
}

// On a device that plays in real time (the paced null sink), so that the mouth is drawn at every
// frame as the kiosk draws it; ALSA's null device would race through the sound.
// One range of frames per second for every command that makes frames.
TEST(CliFps, SayRenderAndSoakTakeTheSameRange) {
    for (const std::vector<std::string>& command :
         {std::vector<std::string>{"say", "Olá", "--out", "x.mp4"},
          std::vector<std::string>{"render", "--phones", "x.phones", "--frames", "x"},
          std::vector<std::string>{"soak", "--utterances", "1"}}) {
        for (const char* fps : {"0", "241"}) {
            std::vector<std::string> args = command;
            args.insert(args.end(), {"--fps", fps});
            const auto r = run(args);
            EXPECT_EQ(r.status, 2) << command[0] << " " << fps;
            EXPECT_THAT(r.err, HasSubstr("frames per second as a number from 1 to 240"))
                << command[0];
        }
    }
}

TEST(CliSoak, ReportsTheResidentMemoryOverTheWholePath) {
    test::TempDir dir;
    ROSTO_PACED_DEVICE(sink, dir);
    const auto r = run({"soak", "--utterances", "2", "--every", "1", "--warm-up", "1"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_THAT(r.out, HasSubstr("soak: 2 utterances, "));
    std::smatch m;
    ASSERT_TRUE(std::regex_search(
        r.out, m,
        std::regex("soak: utterances=2 frames=([0-9]+) audio_s=[0-9.]+ rss_start_kb=([0-9]+) "
                   "rss_after_warm_up_kb=[0-9]+ rss_end_kb=[0-9]+ rss_max_kb=[0-9]+ "
                   "growth_after_warm_up_kb=-?[0-9]+\n")))
        << r.out;
    EXPECT_GT(std::stol(m[1]), 20);    // the frames of two sentences at 25 fps
    EXPECT_GT(std::stol(m[2]), 1000);  // a real figure, not a missing one
    EXPECT_EQ(run({"soak", "--utterances", "0"}).status, kExitBadInput);
}

}  // namespace
}  // namespace rosto::cli
