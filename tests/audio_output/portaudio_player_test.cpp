// Audio output with the real PortAudio on ALSA's file and null PCMs (no sound card here), the
// callback's logic driven directly.

#include "rosto/audio_output/portaudio_player.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

#include "support/temp_dir.hpp"

namespace rosto::audio_output {
namespace {

using ::testing::HasSubstr;

synth::Utterance tone(double seconds, int rate = 22050) {
    synth::Utterance u;
    u.sampleRate = rate;
    const auto n = static_cast<size_t>(seconds * rate);
    for (size_t i = 0; i < n; ++i) {
        // never 0, so the played samples are told apart from the device's priming silence
        u.samples.push_back(static_cast<int16_t>(
            8000 * std::sin(2 * 3.14159265 * 440 * static_cast<double>(i) / rate) +
            (i % 2 == 0 ? 3 : -3)));
    }
    return u;
}

// Points ALSA at a configuration of our own; must run before PortAudio starts in this process
// (each test runs in a process of its own).
void useAlsaConfig(const std::filesystem::path& dir, const std::string& conf) {
    std::ofstream(dir / "asound.conf") << conf;
    ::setenv("ALSA_CONFIG_PATH",
             ("/usr/share/alsa/alsa.conf:" + (dir / "asound.conf").string()).c_str(), 1);
}

TEST(AudioClock, HeardSampleFromDacTime) {
    // a buffer starting at sample 22050 reaches the DAC at t = 10.0 s; 0.25 s later it is 22050 +
    // 5512.5
    EXPECT_DOUBLE_EQ(heardSample(22050, 10.0, 10.25, 22050), 22050 + 5512.5);
    // before its DAC time, the previous buffer's samples are still being heard
    EXPECT_NEAR(heardSample(1000, 5.0, 4.99, 10000), 900, 1e-9);
}

TEST(Callback, CopiesTheSamplesThenSilence) {
    const synth::Utterance u = tone(0.05);
    PlaybackState s;
    s.reset(u);
    std::vector<int16_t> played;
    std::vector<int16_t> buffer(256);
    double dac = 1.0;
    while (fillBuffer(s, buffer.data(), buffer.size(), dac)) {
        played.insert(played.end(), buffer.begin(), buffer.end());
        dac += 256.0 / 22050;
    }
    played.insert(played.end(), buffer.begin(), buffer.end());
    ASSERT_GE(played.size(), u.samples.size());
    EXPECT_TRUE(std::equal(u.samples.begin(), u.samples.end(), played.begin()));
    EXPECT_TRUE(std::all_of(played.begin() + static_cast<long>(u.samples.size()), played.end(),
                            [](int16_t v) { return v == 0; }));
    EXPECT_TRUE(s.drained.load());
    EXPECT_EQ(s.sequence.load() % 2, 0u);
    EXPECT_DOUBLE_EQ(s.dacTime.load(), dac);
}

TEST(Callback, BargeInFadesOutWithinTenMilliseconds) {
    const synth::Utterance u = tone(1.0);
    PlaybackState s;
    s.reset(u);
    std::vector<int16_t> buffer(256);
    for (int i = 0; i < 10; ++i) {
        ASSERT_TRUE(fillBuffer(s, buffer.data(), buffer.size(), 0));
    }
    s.stopRequested = true;
    std::vector<int16_t> after;
    while (fillBuffer(s, buffer.data(), buffer.size(), 0)) {
        after.insert(after.end(), buffer.begin(), buffer.end());
    }
    after.insert(after.end(), buffer.begin(), buffer.end());
    EXPECT_EQ(s.stoppedAt.load(), 2560u);
    const auto fade = static_cast<size_t>(22050 * playback::kStopFadeMs / 1000);
    // the fade never exceeds the signal and ends in silence; no click of full amplitude after it
    for (size_t i = 0; i < after.size(); ++i) {
        EXPECT_LE(std::abs(after[i]), std::abs(u.samples[2560 + i]) + 1) << i;
        if (i >= fade) {
            EXPECT_EQ(after[i], 0) << i;
        }
    }
    EXPECT_LT(after.size(), fade + 256 + 1);  // done at the next buffer after the fade
}

TEST(PortAudioPlayer, PlaysExactlyTheUtterancesSamplesOnAlsaFilePcm) {
    test::TempDir dir;
    const auto played = dir.path() / "played.raw";
    useAlsaConfig(
        dir.path(),
        "pcm.!default { type file slave.pcm \"nullsink\" file \"" + played.string() +
            "\" format \"raw\" }\npcm.nullsink { type null }\nctl.!default { type hw card 0 }\n");
    std::vector<std::string> warnings;
    const synth::Utterance u = tone(0.5);
    {
        PortAudioPlayer player([&](const std::string& w) { warnings.push_back(w); });
        player.play(u);
        ASSERT_FALSE(player.usingWallClock()) << (warnings.empty() ? "" : warnings[0]);
        for (int i = 0; i < 500 && !player.finished(); ++i) {
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
        EXPECT_TRUE(player.finished());
        EXPECT_NEAR(player.heardMs(), u.audioMs(), 1e-6);
    }
    std::ifstream again(played, std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(again)),
                            std::istreambuf_iterator<char>());
    std::vector<int16_t> samples(bytes.size() / 2);
    std::memcpy(samples.data(), bytes.data(), samples.size() * 2);
    // PortAudio primes the device with silence first
    const auto first =
        std::find_if(samples.begin(), samples.end(), [](int16_t v) { return v != 0; });
    ASSERT_NE(first, samples.end());
    const auto priming = static_cast<size_t>(first - samples.begin());
    EXPECT_LE(priming, 4096u);
    ASSERT_GE(samples.size() - priming, u.samples.size());
    EXPECT_TRUE(std::equal(u.samples.begin(), u.samples.end(), first)) << "priming " << priming;
    EXPECT_TRUE(warnings.empty());
}

TEST(PortAudioPlayer, NoDeviceFallsBackToTheWallClockWithAWarning) {
    test::TempDir dir;
    useAlsaConfig(dir.path(),
                  "pcm.!default { type hw card 42 }\nctl.!default { type hw card 42 }\n");
    std::vector<std::string> warnings;
    double fakeNow = 100.0;
    PortAudioPlayer player([&](const std::string& w) { warnings.push_back(w); },
                           [&] { return fakeNow; });
    const synth::Utterance u = tone(0.3);
    player.play(u);
    EXPECT_TRUE(player.usingWallClock());
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_THAT(warnings[0], HasSubstr("going on against the wall clock"));
    EXPECT_DOUBLE_EQ(player.heardMs(), 0);
    fakeNow += 0.1;
    EXPECT_NEAR(player.heardMs(), 100, 1e-6);
    EXPECT_FALSE(player.finished());
    fakeNow += 0.25;
    EXPECT_NEAR(player.heardMs(), u.audioMs(), 1e-6);
    EXPECT_TRUE(player.finished());
}

// ALSA and JACK would print pages of probing noise here; the player keeps them out of the log
// without taking the process's stderr away from other threads: the one warning is all there is.
// A kiosk without a sound card speaks hundreds of utterances: the log gets one warning.
TEST(PortAudioPlayer, NoDeviceWarnsOnceNotAtEveryUtterance) {
    test::TempDir dir;
    useAlsaConfig(dir.path(),
                  "pcm.!default { type hw card 42 }\nctl.!default { type hw card 42 }\n");
    std::vector<std::string> warnings;
    PortAudioPlayer player([&](const std::string& w) { warnings.push_back(w); });
    const synth::Utterance u = tone(0.05);
    for (int i = 0; i < 5; ++i) {
        player.play(u);
        EXPECT_TRUE(player.usingWallClock());
    }
    EXPECT_EQ(warnings.size(), 1u);
}

TEST(PortAudioPlayer, NoDeviceLeavesStderrToTheProgram) {
    test::TempDir dir;
    useAlsaConfig(dir.path(),
                  "pcm.!default { type hw card 42 }\nctl.!default { type hw card 42 }\n");
    std::vector<std::string> warnings;
    ::testing::internal::CaptureStderr();
    {
        PortAudioPlayer player([&](const std::string& w) { warnings.push_back(w); });
        const synth::Utterance u = tone(0.1);
        player.play(u);
        std::fprintf(stderr, "still ours\n");
    }
    const std::string printed = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(printed, "still ours\n");
    EXPECT_EQ(warnings.size(), 1u);
}

TEST(PortAudioPlayer, DeviceLostMidUtteranceGoesOnAgainstTheWallClock) {
    test::TempDir dir;
    // ALSA's file PCM writing to /dev/full fails once the stream runs: a device that dies.
    useAlsaConfig(
        dir.path(),
        "pcm.!default { type file slave.pcm \"nullsink\" file \"/dev/full\" format \"raw\" }\n"
        "pcm.nullsink { type null }\n");
    std::vector<std::string> warnings;
    double fakeNow = 10.0;
    PortAudioPlayer player([&](const std::string& w) { warnings.push_back(w); },
                           [&] { return fakeNow; });
    const synth::Utterance u = tone(2.0);
    player.play(u);
    ASSERT_FALSE(player.usingWallClock()) << "the device should open";
    for (int i = 0; i < 300 && !player.usingWallClock(); ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        player.heardMs();
    }
    ASSERT_TRUE(player.usingWallClock());
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_THAT(warnings[0], HasSubstr("stopped mid-utterance"));
    // the utterance goes on from where it was, against the wall clock, to its end
    const double from = player.heardMs();
    EXPECT_LT(from, u.audioMs());
    fakeNow += 0.5;
    EXPECT_NEAR(player.heardMs(), std::min(u.audioMs(), from + 500), 1e-6);
    fakeNow += 2.0;
    EXPECT_TRUE(player.finished());
}

}  // namespace
}  // namespace rosto::audio_output
