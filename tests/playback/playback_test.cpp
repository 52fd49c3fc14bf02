// The sync loop against a fake clock, with the silent WallClockAudio as its audio clock.

#include "rosto/playback/playback.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "rosto/synth/phonetic_tables.hpp"
#include "support/synthetic_base.hpp"

namespace rosto::playback {
namespace {

synth::Utterance tone(double seconds, int rate = 22050) {
    synth::Utterance u;
    u.sampleRate = rate;
    u.samples.assign(static_cast<size_t>(seconds * rate), 1000);
    return u;
}

// A frame sink that hands each frame to a function.
struct SinkTo : FrameSink {
    explicit SinkTo(std::function<void(const synth::RgbaImage&)> f) : take(std::move(f)) {}
    void present(const synth::RgbaImage& mouth) override { take(mouth); }
    std::function<void(const synth::RgbaImage&)> take;
};

TEST(WallClockAudio, RunsOnItsClockStopsWithAFadeAndResumesWhereTold) {
    double now = 5.0;
    WallClockAudio audio([&] { return core::Seconds(now); });
    const synth::Utterance u = tone(1.0);
    audio.play(u);
    EXPECT_DOUBLE_EQ(audio.heard().count(), 0);
    now += 0.25;
    EXPECT_NEAR(audio.heard().count(), 250, 1e-9);
    EXPECT_FALSE(audio.finished());
    audio.stop();
    EXPECT_NEAR(audio.stoppedAt().count(), 250, 1e-9);
    now += 1.0;
    EXPECT_NEAR(audio.heard().count(), 250 + kStopFadeMs, 1e-9);
    EXPECT_TRUE(audio.finished());
    audio.continueFrom(1000, 900);
    EXPECT_NEAR(audio.heard().count(), 900, 1e-9);
    now += 0.5;
    EXPECT_NEAR(audio.heard().count(), 1000, 1e-9);
    EXPECT_TRUE(audio.finished());
}

// The sync loop against a fake clock (no device: the wall clock is the audio clock here).
class SyncLoop : public ::testing::Test {
  protected:
    synth::VisemeTrack trackOf(std::vector<synth::TimedPhone> phones) {
        synth::Transcription t;
        t.phones = std::move(phones);
        return synth::buildVisemeTrack(t, tables);
    }

    const synth::PhoneticTables tables = synth::PhoneticTables::load(
        std::string(ROSTO_SOURCE_CONFIG_DIR) + "/phonetics/pt-br.visemes");
    const synth::ImageBase base = test::makeSyntheticBase(tables, {120, 120, 20, 30, 80, 70});
    double fakeNow = 50.0;
    WallClockAudio player{[this] { return core::Seconds(fakeNow); }};
};

TEST_F(SyncLoop, FramesAreRenderedForTheMomentTheyAreShown) {
    const synth::Utterance u = tone(1.0);
    const synth::VisemeTrack track =
        trackOf({{"p", 0, 300, 0}, {"a", 300, 400, 0}, {"#", 700, 300, 0}});
    // Rendering takes 4 ms of the 16.7 ms between refreshes: a frame computed "now" would be late.
    int shown = 0;
    SinkTo sink([&](const synth::RgbaImage&) { ++shown; });
    const auto stats = playWithFace(
        u, track, base, tables.restViseme(), player, {}, &sink,
        {[&] { return core::Seconds(fakeNow); },
         [&](core::Seconds until) { fakeNow = std::max(fakeNow + 0.004, until.count()); }});
    EXPECT_GT(shown, 55);
    EXPECT_GT(stats.frames, 55);
    EXPECT_NEAR(stats.meanLagMs, 0, 0.5);
    EXPECT_LE(std::abs(stats.worstLagMs), 1.0);
    EXPECT_TRUE(stats.withinAtsc());
}

TEST_F(SyncLoop, BargeInSilencesAndTheMouthMorphsToRest) {
    const synth::Utterance u = tone(2.0);
    const synth::VisemeTrack track =
        trackOf({{"m", 0, 200, 0}, {"a", 200, 1600, 0}, {"#", 1800, 200, 0}});
    std::vector<synth::RgbaImage> frames;
    std::vector<double> at;
    const double start = fakeNow;
    PlaybackOptions options;
    options.bargeInAt = core::Millis(600);  // while the mouth opens for the long [a]
    SinkTo sink([&](const synth::RgbaImage& f) {
        frames.push_back(f);
        at.push_back((fakeNow - start) * 1000);
    });
    playWithFace(u, track, base, tables.restViseme(), player, options, &sink,
                 {[&] { return core::Seconds(fakeNow); },
                  [&](core::Seconds until) { fakeNow = std::max(fakeNow, until.count()); }});
    // audio stopped at the barge-in, and the whole show ended long before the 2 s utterance
    EXPECT_NEAR(player.stoppedAt().count(), 600, 20);
    EXPECT_LT(at.back(),
              600 + 60 + 120 + 40);  // finish the movement, morph to rest, a frame or two
    // no snap: consecutive frames stay close, and the last one is the rest pose
    synth::Renderer renderer(base);
    synth::RgbaImage rest;
    synth::Pose restPose;
    restPose.from = restPose.to = tables.restViseme();
    restPose.anchors = base.mouths[tables.restViseme()].anchors;
    renderer.renderMouth(restPose, rest);
    const auto difference = [](const synth::RgbaImage& a, const synth::RgbaImage& b) {
        double sum = 0;
        for (size_t i = 0; i < a.pixels.size(); ++i) {
            sum += std::abs(int(a.pixels[i]) - int(b.pixels[i]));
        }
        return sum / static_cast<double>(a.pixels.size());
    };
    double largestStep = 0;
    for (size_t i = 1; i < frames.size(); ++i) {
        largestStep = std::max(largestStep, difference(frames[i - 1], frames[i]));
    }
    const double restToOpen = difference(frames[frames.size() / 2], rest);
    EXPECT_LT(largestStep, 0.35 * std::max(restToOpen, 1.0)) << "a frame jumped";
    EXPECT_LT(difference(frames.back(), rest), 0.5);
}

TEST(AvStats, MeanRangeAndWorstKeepTheirSigns) {
    AvStats stats;
    for (const double lag : {4.0, -20.0, 10.0, 6.0}) {
        stats.add(lag);
    }
    EXPECT_EQ(stats.frames, 4);
    EXPECT_DOUBLE_EQ(stats.meanLagMs, 0.0);
    EXPECT_DOUBLE_EQ(stats.minLagMs, -20.0);
    EXPECT_DOUBLE_EQ(stats.maxLagMs, 10.0);
    EXPECT_DOUBLE_EQ(stats.worstLagMs, -20.0) << "the largest in magnitude, audio early";
    EXPECT_FALSE(stats.withinAtsc()) << "audio 20 ms early is outside -15";
    AvStats late;
    late.add(30);
    late.add(44);
    EXPECT_DOUBLE_EQ(late.meanLagMs, 37);
    EXPECT_TRUE(late.withinAtsc());
    late.add(46);
    EXPECT_FALSE(late.withinAtsc());
}

// A frame that took longer than a refresh is dropped: the next one is rendered for the refresh
// after, never shown late for a moment already past.
TEST_F(SyncLoop, AFrameTooLateForItsRefreshIsDroppedNotShownStale) {
    const synth::Utterance u = tone(1.0);
    const synth::VisemeTrack track =
        trackOf({{"p", 0, 300, 0}, {"a", 300, 400, 0}, {"#", 700, 300, 0}});
    const double period = 1.0 / 60;
    std::vector<double> shownAt;  // the frames drawn in time
    int frames = 0;
    bool slow = false;
    SinkTo sink([&](const synth::RgbaImage&) {
        if (!slow) {
            shownAt.push_back(fakeNow);
        }
    });
    const auto stats = playWithFace(u, track, base, tables.restViseme(), player, {}, &sink,
                                    {[&] { return core::Seconds(fakeNow); },
                                     [&](core::Seconds until) {
                                         // every fifth frame takes 2.5 refreshes to draw and misses
                                         // its own
                                         slow = ++frames % 5 == 0;
                                         fakeNow = std::max(fakeNow + (slow ? 2.5 * period : 0.004),
                                                            until.count());
                                     }});
    ASSERT_GT(shownAt.size(), 20u);
    for (size_t i = 1; i < shownAt.size(); ++i) {
        const double refreshes = (shownAt[i] - shownAt[0]) / period;
        EXPECT_NEAR(refreshes, std::round(refreshes), 1e-6) << "frame " << i << " off its refresh";
    }
    EXPECT_GT(stats.frames, 20);
}

// The lead the sync learns covers the time from drawing to the screen, never more than two of
// the screen's own frames: a 30 Hz display allows twice the lead of a 60 Hz one.
TEST_F(SyncLoop, TheLeadLearntIsBoundedByTwoFramesOfTheScreenItIsGiven) {
    const synth::Utterance u = tone(3.0);
    const synth::VisemeTrack track = trackOf({{"a", 0, 3000, 0}});
    for (const double hz : {60.0, 30.0}) {
        const core::Seconds period = core::framePeriodAt(hz);
        SpeechInSync sync(
            base, tables.restViseme(), player, [this] { return core::Seconds(fakeNow); },
            core::Millis(120), period);
        sync.start(u, track);
        synth::RgbaImage mouth;
        fakeNow += 0.01;                // the audio clock runs: the frames are measured
        for (int i = 0; i < 20; ++i) {  // 10 ms more lead each frame: bounded by the 7th
            ASSERT_TRUE(sync.draw(core::Millis(0), mouth));
            fakeNow += 0.1;  // each frame reaches the screen 100 ms after it was drawn
            sync.shown();
        }
        EXPECT_NEAR(sync.estimatedLead().count(), core::Millis(2 * period).count(), 1e-9) << hz;
    }
}

TEST(RefreshRate, AReportedRateIsUsedWhereTheLoopCanKeepItAnd60HzOtherwise) {
    EXPECT_EQ(core::usableRefreshHz(75), 75);
    EXPECT_EQ(core::usableRefreshHz(0), core::kKioskRefreshHz) << "a driver that does not say";
    EXPECT_EQ(core::usableRefreshHz(1000), core::kKioskRefreshHz);
    EXPECT_NEAR(core::framePeriodAt(50).count(), 0.02, 1e-12);
}

}  // namespace
}  // namespace rosto::playback
