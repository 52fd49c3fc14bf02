// Audio output with the real PortAudio on ALSA's file and null PCMs (no sound card here), the
// callback's logic driven directly.

#include "rosto/audio_output/portaudio_player.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <thread>

#include "support/paced_audio.hpp"
#include "support/quiet_audio.hpp"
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
    test::useAlsaConfigFile(dir, dir / "asound.conf");
}

// ALSA's default device writes what it plays to `file` (raw mono int16), then discards it.
void useAlsaFilePcm(const std::filesystem::path& dir, const std::filesystem::path& file) {
    useAlsaConfig(dir, "pcm.!default { type file slave.pcm \"nullsink\" file \"" + file.string() +
                           "\" format \"raw\" }\npcm.nullsink { type null }\n"
                           "ctl.!default { type hw card 0 }\n");
}

std::vector<int16_t> readRaw(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::vector<int16_t> samples(bytes.size() / 2);
    std::memcpy(samples.data(), bytes.data(), samples.size() * 2);
    return samples;
}

// Waits, on the steady clock, until `done` or 30 s have passed: a loaded machine may take long to
// schedule the audio thread, and the devices used here are not paced, so the wait ends as soon as
// the callback has run. True when `done`.
template <typename Done>
bool waitFor(Done done) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (!done()) {
        if (std::chrono::steady_clock::now() > deadline) {
            return false;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return true;
}

// Plays `u` and waits until the player says all of it was heard.
void playToTheEnd(PortAudioPlayer& player, const synth::Utterance& u,
                  const std::vector<std::string>& warnings) {
    player.play(u);
    ASSERT_FALSE(player.usingWallClock()) << (warnings.empty() ? "" : warnings[0]);
    EXPECT_TRUE(waitFor([&] { return player.finished(); }));
    EXPECT_NEAR(player.heard().count(), u.audioMs(), 1e-6);
}

TEST(AudioClock, HeardSampleFromDacTime) {
    // a buffer starting at sample 22050 reaches the DAC at t = 10.0 s; 0.25 s later it is 22050 +
    // 5512.5
    EXPECT_DOUBLE_EQ(heardSample(22050, 10.0, 10.25, 22050), 22050 + 5512.5);
    // before its DAC time, the previous buffer's samples are still being heard
    EXPECT_NEAR(heardSample(1000, 5.0, 4.99, 10000), 900, 1e-9);
}

// Buffers from the callback until utterance `generation` is delivered (and one more).
std::vector<int16_t> playOut(PlaybackState& s, uint32_t generation, double& dac) {
    std::vector<int16_t> played;
    std::vector<int16_t> buffer(256);
    for (int i = 0; i < 100000; ++i) {
        fillBuffer(s, buffer.data(), buffer.size(), dac);
        dac += 256.0 / 22050;
        played.insert(played.end(), buffer.begin(), buffer.end());
        if (s.drainedGeneration.load() == generation && i > 0) {
            break;
        }
    }
    return played;
}

TEST(Callback, CopiesTheSamplesThenSilence) {
    const synth::Utterance u = tone(0.05);
    PlaybackState s;
    s.sampleRate = 22050;
    s.submit(u.samples, 1);
    double dac = 1.0;
    const std::vector<int16_t> played = playOut(s, 1, dac);
    ASSERT_GE(played.size(), u.samples.size());
    EXPECT_TRUE(std::equal(u.samples.begin(), u.samples.end(), played.begin()));
    EXPECT_TRUE(std::all_of(played.begin() + static_cast<long>(u.samples.size()), played.end(),
                            [](int16_t v) { return v == 0; }));
    EXPECT_EQ(s.drainedGeneration.load(), 1u);
    EXPECT_EQ(s.sequence.load() % 2, 0u);
    EXPECT_DOUBLE_EQ(s.dacTime.load(), dac - 256.0 / 22050);
}

// One stream for a whole session: silence before, between and after utterances, each one played
// from its first sample when it is handed over, and the timing says which one it is about.
TEST(Callback, PlaysSilenceBetweenUtterancesHandedOverOneAfterAnother) {
    PlaybackState s;
    s.sampleRate = 22050;
    std::vector<int16_t> buffer(256);
    fillBuffer(s, buffer.data(), buffer.size(), 0);
    EXPECT_TRUE(std::all_of(buffer.begin(), buffer.end(), [](int16_t v) { return v == 0; }));
    EXPECT_EQ(s.timedGeneration.load(), 0u);
    const synth::Utterance first = tone(0.03);
    const synth::Utterance second = tone(0.02);
    double dac = 0;
    s.submit(first.samples, 1);
    const std::vector<int16_t> a = playOut(s, 1, dac);
    s.submit(second.samples, 2);
    fillBuffer(s, buffer.data(), buffer.size(), dac);
    EXPECT_EQ(s.timedGeneration.load(), 2u);
    EXPECT_DOUBLE_EQ(s.bufferStart.load(), 0);
    EXPECT_TRUE(std::equal(buffer.begin(), buffer.end(), second.samples.begin()));
    EXPECT_TRUE(std::equal(first.samples.begin(), first.samples.end(), a.begin()));
}

// A hand-over that meets the lock held waits for the next buffer; the callback never blocks.
TEST(Callback, NeverWaitsForTheHandOver) {
    PlaybackState s;
    s.sampleRate = 22050;
    const synth::Utterance u = tone(0.03);
    s.submit(u.samples, 1);
    std::vector<int16_t> buffer(256);
    {
        const std::lock_guard<std::mutex> held(s.handover);
        fillBuffer(s, buffer.data(), buffer.size(), 0);
        EXPECT_EQ(s.timedGeneration.load(), 0u);
        EXPECT_EQ(buffer[0], 0);
    }
    fillBuffer(s, buffer.data(), buffer.size(), 0);
    EXPECT_EQ(s.timedGeneration.load(), 1u);
    EXPECT_EQ(buffer[0], u.samples[0]);
}

TEST(Callback, VolumeScalesTheSamples) {
    PlaybackState s;
    s.sampleRate = 22050;
    const synth::Utterance u = tone(0.03);
    s.submit(u.samples, 1);
    s.gain = 0.5f;
    std::vector<int16_t> buffer(256);
    fillBuffer(s, buffer.data(), buffer.size(), 0);
    for (size_t i = 0; i < buffer.size(); ++i) {
        EXPECT_NEAR(buffer[i], u.samples[i] * 0.5, 0.51) << i;
    }
}

TEST(Callback, BargeInFadesOutWithinTenMilliseconds) {
    const synth::Utterance u = tone(1.0);
    PlaybackState s;
    s.sampleRate = 22050;
    s.submit(u.samples, 1);
    std::vector<int16_t> buffer(256);
    for (int i = 0; i < 10; ++i) {
        fillBuffer(s, buffer.data(), buffer.size(), 0);
        ASSERT_NE(s.drainedGeneration.load(), 1u);
    }
    s.stopGeneration = 1;
    double dac = 0;
    const std::vector<int16_t> after = playOut(s, 1, dac);
    EXPECT_EQ(s.stoppedAtSample.load(), 2560u);
    const auto fade = static_cast<size_t>(22050 * playback::kStopFadeMs / 1000);
    // the fade never exceeds the signal and ends in silence; no click of full amplitude after it
    for (size_t i = 0; i < after.size(); ++i) {
        EXPECT_LE(std::abs(after[i]), std::abs(u.samples[2560 + i]) + 1) << i;
        if (i >= fade) {
            EXPECT_EQ(after[i], 0) << i;
        } else {  // a straight ramp from the signal down to nothing over the fade
            EXPECT_NEAR(after[i], u.samples[2560 + i] * (1.0 - static_cast<double>(i) / fade), 1.0)
                << i;
        }
    }
    EXPECT_LT(after.size(), fade + 2 * 256 + 1);  // done at the next buffer after the fade
}

// A device that plays at the real rate, simulated buffer by buffer: the callback runs every
// 256 samples of stream time (late by `lateS` once, an underrun), each buffer reaching the DAC
// `latencyS` after the callback (as PulseAudio reports it, or, with `reportsDac` false, as the
// player reckons it from the latency). Returns the heard sample of utterance 1 at the end of each
// period until `untilS` of stream time.
std::vector<double> heardOnAPacedDevice(const synth::Utterance& u, double latencyS, bool reportsDac,
                                        double untilS, double lateAtS = -1, double lateS = 0) {
    PlaybackState s;
    s.sampleRate = u.sampleRate;
    s.submit(u.samples, 1);
    std::vector<int16_t> buffer(256);
    std::vector<double> heard;
    const double period = 256.0 / u.sampleRate;
    bool wasLate = false;
    for (double now = 1.0; now < 1.0 + untilS; now += period) {
        if (!wasLate && lateAtS >= 0 && now - 1.0 >= lateAtS) {
            now += lateS;  // the callback comes late; the device played silence meanwhile
            wasLate = true;
        }
        fillBuffer(s, buffer.data(), buffer.size(),
                   bufferDacTime(reportsDac ? now + latencyS : 0, now, latencyS));
        const std::optional<double> sample =
            heardSampleOf(s.latestTiming(), 1, u.samples.size(), now + period, u.sampleRate);
        heard.push_back(sample.value_or(-1));
    }
    return heard;
}

// On a paced device the end is heard one latency after the last sample was delivered: the
// buffers of silence after it must still say how far the utterance's time has gone (they said
// "the utterance's end, one latency from now" for ever, and the kiosk waited for ever).
TEST(Callback, OnAPacedDeviceTheEndIsHeardOneLatencyAfterDelivery) {
    const synth::Utterance u = tone(0.5);
    const double count = static_cast<double>(u.samples.size());
    for (const double latency : {0.02, 0.2, 2.0}) {
        for (const bool reportsDac : {true, false}) {
            const std::vector<double> heard = heardOnAPacedDevice(u, latency, reportsDac, 5.0);
            SCOPED_TRACE("latency " + std::to_string(latency) +
                         (reportsDac ? "" : ", no DAC time"));
            ASSERT_FALSE(heard.empty());
            EXPECT_DOUBLE_EQ(heard.back(), count);
            EXPECT_TRUE(std::is_sorted(heard.begin(), heard.end()));
            // half-way through, what is heard is half a second minus the latency into it
            const double period = 256.0 / u.sampleRate;
            const auto at = [&](double t) { return heard[static_cast<size_t>(t / period)]; };
            EXPECT_NEAR(at(0.25 + latency), 0.25 * u.sampleRate, 256 + 1);
            EXPECT_LT(at(0.45 + latency), count);
            EXPECT_DOUBLE_EQ(at(0.55 + latency), count);
        }
    }
}

// An underrun (the callback 300 ms late) does not keep the end from being heard.
TEST(Callback, AnUnderrunStillReachesTheEnd) {
    const synth::Utterance u = tone(0.5);
    const std::vector<double> heard = heardOnAPacedDevice(u, 0.1, true, 3.0, 0.2, 0.3);
    EXPECT_DOUBLE_EQ(heard.back(), static_cast<double>(u.samples.size()));
}

TEST(Callback, BufferDacTimeIsTheReportedOneOrOneLatencyFromNow) {
    EXPECT_DOUBLE_EQ(bufferDacTime(12.5, 12.0, 0.3), 12.5);
    EXPECT_DOUBLE_EQ(bufferDacTime(0, 12.0, 0.3), 12.3);
}

TEST(Callback, NoHeardSampleBeforeTheUtteranceIsTaken) {
    BufferTiming t;
    t.generation = 3;
    EXPECT_FALSE(heardSampleOf(t, 4, 100, 1.0, 22050).has_value());
    t.generation = 4;
    t.delivered = 50;
    EXPECT_DOUBLE_EQ(heardSampleOf(t, 4, 100, 1.0, 22050).value(), 50);  // never past delivery
}

TEST(StallWatch, StallsOnlyWhenTheHeardTimeStandsStillLongerThanTheLimit) {
    StallWatch watch(core::Seconds(3.0));
    EXPECT_FALSE(watch.stalled(0, core::Seconds(10.0)));
    EXPECT_FALSE(
        watch.stalled(0, core::Seconds(12.9)));  // the stream's first buffers, held by the server
    EXPECT_FALSE(watch.stalled(40, core::Seconds(13.5)));
    EXPECT_FALSE(watch.stalled(40, core::Seconds(16.4)));
    EXPECT_TRUE(watch.stalled(40, core::Seconds(16.6)));
    EXPECT_FALSE(watch.stalled(41, core::Seconds(16.7)));  // moving again
}

TEST(PortAudioPlayer, PlaysExactlyTheUtterancesSamplesOnAlsaFilePcm) {
    test::TempDir dir;
    const auto played = dir.path() / "played.raw";
    useAlsaFilePcm(dir.path(), played);
    std::vector<std::string> warnings;
    const synth::Utterance u = tone(0.5);
    {
        PortAudioPlayer player([&](const std::string& w) { warnings.push_back(w); });
        playToTheEnd(player, u, warnings);
    }
    const std::vector<int16_t> samples = readRaw(played);
    // Silence first (PortAudio primes the device with it; how much depends on the buffer sizes
    // ALSA chose, so no fixed bound), then exactly the utterance (whose samples are never 0), then
    // only silence.
    const auto first =
        std::find_if(samples.begin(), samples.end(), [](int16_t v) { return v != 0; });
    ASSERT_NE(first, samples.end());
    const auto priming = static_cast<size_t>(first - samples.begin());
    EXPECT_LE(priming, samples.size() / 2) << "more silence before the utterance than after it";
    ASSERT_GE(samples.size() - priming, u.samples.size());
    EXPECT_TRUE(std::equal(u.samples.begin(), u.samples.end(), first)) << "priming " << priming;
    EXPECT_TRUE(std::all_of(first + static_cast<long>(u.samples.size()), samples.end(),
                            [](int16_t v) { return v == 0; }));
    EXPECT_TRUE(warnings.empty());
}

// A session's utterances go out through one stream: ALSA's file PCM would start its file anew
// if the stream were reopened, so both utterances in the file, in order, prove it stayed open.
// stop() reaches the device: what it plays is what came before the stop (where the player says
// it stopped, on the stream's own count of samples) and the fade, not a sample more. The
// utterance is long (300 s; ALSA's file PCM, unpaced, takes 30 s in about a third of a second)
// so that the stop lands inside it however loaded the machine; the bounds are counts, not times.
TEST(PortAudioPlayer, StopEndsWhatTheDevicePlaysWithAFade) {
    test::TempDir dir;
    const auto played = dir.path() / "played.raw";
    useAlsaFilePcm(dir.path(), played);
    std::vector<std::string> warnings;
    const synth::Utterance u = tone(300);
    double stoppedAtSample = 0;
    {
        PortAudioPlayer player([&](const std::string& w) { warnings.push_back(w); });
        player.prepare(22050);
        player.play(u);
        player.stop();
        EXPECT_TRUE(waitFor([&] { return player.finished(); }));
        stoppedAtSample = player.stoppedAt().count() * 22050 / 1000;
        ASSERT_LT(stoppedAtSample, static_cast<double>(u.samples.size()))
            << "stopped before the end";
    }
    const std::vector<int16_t> samples = readRaw(played);
    const auto last =
        std::find_if(samples.rbegin(), samples.rend(), [](int16_t v) { return v != 0; });
    ASSERT_NE(last, samples.rend());
    const auto first =
        std::find_if(samples.begin(), samples.end(), [](int16_t v) { return v != 0; });
    const size_t heard =
        static_cast<size_t>(samples.rend() - last) - static_cast<size_t>(first - samples.begin());
    EXPECT_LE(static_cast<double>(heard),
              stoppedAtSample + static_cast<double>(fadeSamples(22050)) + 1)
        << "the stop did not reach the device";
    EXPECT_GE(static_cast<double>(heard) + 1, stoppedAtSample) << "what came before it was played";
    EXPECT_TRUE(warnings.empty());
}

TEST(PortAudioPlayer, KeepsOneStreamOpenAcrossUtterances) {
    test::TempDir dir;
    const auto played = dir.path() / "played.raw";
    useAlsaFilePcm(dir.path(), played);
    std::vector<std::string> warnings;
    synth::Utterance first = tone(0.2);
    synth::Utterance second = tone(0.3);
    second.samples[0] = 4321;  // told apart from the first
    {
        PortAudioPlayer player([&](const std::string& w) { warnings.push_back(w); });
        player.prepare(22050);
        playToTheEnd(player, first, warnings);
        playToTheEnd(player, second, warnings);
    }
    const std::vector<int16_t> samples = readRaw(played);
    const auto a =
        std::search(samples.begin(), samples.end(), first.samples.begin(), first.samples.end());
    ASSERT_NE(a, samples.end()) << "the first utterance is not in the file";
    const auto b = std::search(a + static_cast<long>(first.samples.size()), samples.end(),
                               second.samples.begin(), second.samples.end());
    ASSERT_NE(b, samples.end()) << "the second utterance is not after the first";
    EXPECT_TRUE(std::all_of(a + static_cast<long>(first.samples.size()), b,
                            [](int16_t v) { return v == 0; }));
    EXPECT_TRUE(warnings.empty());
}

TEST(PortAudioPlayer, NoDeviceFallsBackToTheWallClockWithAWarning) {
    test::TempDir dir;
    useAlsaConfig(dir.path(),
                  "pcm.!default { type hw card 42 }\nctl.!default { type hw card 42 }\n");
    std::vector<std::string> warnings;
    double fakeNow = 100.0;
    PortAudioPlayer player([&](const std::string& w) { warnings.push_back(w); },
                           [&] { return core::Seconds(fakeNow); });
    const synth::Utterance u = tone(0.3);
    player.play(u);
    EXPECT_TRUE(player.usingWallClock());
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_THAT(warnings[0], HasSubstr("going on against the wall clock"));
    EXPECT_DOUBLE_EQ(player.heard().count(), 0);
    fakeNow += 0.1;
    EXPECT_NEAR(player.heard().count(), 100, 1e-6);
    EXPECT_FALSE(player.finished());
    fakeNow += 0.25;
    EXPECT_NEAR(player.heard().count(), u.audioMs(), 1e-6);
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
                           [&] { return core::Seconds(fakeNow); });
    const synth::Utterance u = tone(2.0);
    player.play(u);
    ASSERT_FALSE(player.usingWallClock()) << "the device should open";
    ASSERT_TRUE(waitFor([&] {
        player.heard().count();  // the player notices the loss when it is asked the time
        return player.usingWallClock();
    }));
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_THAT(warnings[0], HasSubstr("stopped mid-utterance"));
    // the utterance goes on from where it was, against the wall clock, to its end
    const double from = player.heard().count();
    EXPECT_LT(from, u.audioMs());
    fakeNow += 0.5;
    EXPECT_NEAR(player.heard().count(), std::min(u.audioMs(), from + 500), 1e-6);
    fakeNow += 2.0;
    EXPECT_TRUE(player.finished());
}

// The paced device: utterances one after another on one stream, each heard to its end on the
// audio clock, as long as it lasts (within the device's latency and its start-up stall).
TEST(PacedDevice, EveryUtteranceIsHeardToItsEndOnOneStream) {
    test::TempDir dir;
    ROSTO_PACED_DEVICE(sink, dir);
    std::vector<std::string> warnings;
    PortAudioPlayer player([&](const std::string& w) { warnings.push_back(w); });
    player.prepare(22050);
    for (const double seconds : {0.6, 0.4, 0.8}) {
        const synth::Utterance u = tone(seconds);
        const auto started = std::chrono::steady_clock::now();
        playToTheEnd(player, u, warnings);
        const double took =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        EXPECT_GE(took, seconds * 0.95) << "a paced device takes the utterance's own time";
        EXPECT_FALSE(player.usingWallClock());
    }
    EXPECT_TRUE(warnings.empty()) << warnings[0];
}

// A barge-in on the paced device: finished within the fade plus the device's latency.
TEST(PacedDevice, AStopIsFinishedAfterTheFade) {
    test::TempDir dir;
    ROSTO_PACED_DEVICE(sink, dir);
    std::vector<std::string> warnings;
    PortAudioPlayer player([&](const std::string& w) { warnings.push_back(w); });
    player.prepare(22050);
    const synth::Utterance u = tone(5.0);
    player.play(u);
    ASSERT_TRUE(waitFor([&] { return player.heard().count() > 300; }));
    player.stop();
    EXPECT_TRUE(waitFor([&] { return player.finished(); }));
    EXPECT_LT(player.heard().count(), 4000);
    EXPECT_NEAR(player.heard().count(), player.stoppedAt().count() + playback::kStopFadeMs, 0.5);
    EXPECT_TRUE(warnings.empty()) << warnings[0];
}

// A device that stops taking samples mid-utterance (its sink suspended) does not hold the
// session: after kStallS the utterance goes on against the wall clock, with one warning.
TEST(PacedDevice, ASuspendedDeviceFallsBackToTheWallClock) {
    test::TempDir dir;
    ROSTO_PACED_DEVICE(sink, dir);
    std::vector<std::string> warnings;
    PortAudioPlayer player([&](const std::string& w) { warnings.push_back(w); });
    player.prepare(22050);
    const synth::Utterance u = tone(8.0);
    player.play(u);
    ASSERT_TRUE(waitFor([&] { return player.heard().count() > 300; }));
    if (!sink.suspend(true)) {
        GTEST_SKIP() << "pactl could not suspend the sink (Debian: pulseaudio-utils)";
    }
    const double heardBefore = player.heard().count();
    EXPECT_TRUE(waitFor([&] {
        player.heard().count();  // the player notices the stall when it is asked the time
        return player.usingWallClock();
    }));
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_THAT(warnings[0], HasSubstr("stalled mid-utterance"));
    EXPECT_LT(player.heard().count(), heardBefore + 1000) << "the utterance goes on from the stall";
    EXPECT_TRUE(waitFor([&] { return player.finished(); }));
    EXPECT_NEAR(player.heard().count(), u.audioMs(), 1e-6);
    sink.suspend(false);
    // the device is used again for the next utterance
    const synth::Utterance next = tone(0.3);
    playToTheEnd(player, next, warnings);
    EXPECT_FALSE(player.usingWallClock());
}

}  // namespace
}  // namespace rosto::audio_output
