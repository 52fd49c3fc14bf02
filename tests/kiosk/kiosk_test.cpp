// The kiosk stepped frame by frame on a clock of the test's own: real SDL (its dummy driver,
// software rendering), real eSpeak NG, the real dialogue engine and the built-in presenter.
// Input goes in through SDL's event queue, as the hardware's would.

#include "rosto/kiosk/kiosk.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <thread>

#include "kiosk/kiosk_harness.hpp"
#include "rosto/audio_output/portaudio_player.hpp"
#include "rosto/dialogue/script.hpp"
#include "rosto/playback/playback.hpp"
#include "rosto/synth/png_io.hpp"
#include "rosto/synth/viseme_track.hpp"
#include "rosto/ui/display.hpp"
#include "rosto/ui/layout.hpp"
#include "support/quiet_audio.hpp"
#include "support/speech.hpp"
#include "support/tables.hpp"
#include "support/temp_dir.hpp"
#include "support/wording.hpp"

namespace rosto::kiosk {
namespace {

using ::testing::HasSubstr;

TEST(Kiosk, ATouchOnTheWelcomeScreenGreetsAndASideKeyChooses) {
    Harness h;
    h.step();
    EXPECT_TRUE(h.kiosk->engine().onWelcomeScreen());
    EXPECT_EQ(h.kiosk->lastFrame().caption, "Toque na tela para começar");
    h.kiosk->display().simulateTouch(0.5, 0.3);
    ASSERT_TRUE(h.stepUntil([&] { return h.kiosk->speaking(); }, 5));
    EXPECT_EQ(h.kiosk->engine().currentNode(), "inicio");
    EXPECT_THAT(h.kiosk->said(), HasSubstr("Bom dia! Eu sou a Ana"));
    ASSERT_TRUE(h.speakUntilDone());
    h.press("F2");  // the second option: Extrato
    h.step();
    EXPECT_EQ(h.kiosk->engine().currentNode(), "conta_extrato");
}

// The review's finding: after a goodbye that read the account back, Repetir on the welcome
// screen said the last customer's words again. Now the session's end forgets them: the speech
// that carried them, what was typed, the caption; Repetir says the invitation.
TEST(Kiosk, TheEndOfASessionForgetsTheCustomer) {
    Harness h;
    h.kiosk->display().simulateTouch(0.5, 0.3);
    h.step();
    ASSERT_TRUE(h.speakUntilDone());
    // Saldo, then the account number (a secret) typed and sent: its read-back is said
    const auto typeTheAccount = [&h] {
        h.press("F1");
        h.step();
        EXPECT_TRUE(h.speakUntilDone());
        for (const char* digit : {"9", "0", "7", "5", "3", "1"}) {
            h.press(digit);
        }
        h.step();
        h.press("Enter");
        h.step();
        EXPECT_TRUE(h.speakUntilDone());
    };
    typeTheAccount();
    ASSERT_THAT(h.kiosk->said(), HasSubstr("3 1")) << "the read-back of the account";
    EXPECT_GE(h.kiosk->personalSpeechKept(), 1u);
    h.press("Escape");  // the red key: back to the start, forgotten
    h.step();
    EXPECT_EQ(h.kiosk->personalSpeechKept(), 0u);
    ASSERT_TRUE(h.speakUntilDone());
    EXPECT_EQ(h.kiosk->said().find("3 1"), std::string::npos);
    // the whole way again, to the goodbye
    typeTheAccount();
    h.press("1");  // confirmed: the balance of the account "com final 3 1"
    h.step();
    // nobody answers on "mais": a re-prompt, "Precisa de mais tempo?", then the start
    ASSERT_TRUE(h.stepUntil([&] { return h.kiosk->engine().onWelcomeScreen(); }, 90, 0.05));
    ASSERT_TRUE(h.stepUntil(
        [&] { return h.kiosk->lastFrame().caption == "Toque na tela para começar"; }, 30, 0.05));
    EXPECT_EQ(h.kiosk->personalSpeechKept(), 0u);
    EXPECT_EQ(h.kiosk->said().find("3 1"), std::string::npos) << h.kiosk->said();
    h.press("Repeat");
    h.step();
    ASSERT_TRUE(h.speakUntilDone());
    EXPECT_EQ(h.kiosk->said(), "Toque na tela para começar");
    EXPECT_EQ(h.kiosk->lastFrame().caption, "Toque na tela para começar");
}

TEST(Kiosk, ATouchOnAnOptionsButtonChoosesIt) {
    Harness h("banco.yaml", 1080, 1920);  // portrait: no side keys, touch only
    h.kiosk->display().simulateTouch(0.5, 0.3);
    h.step();
    ASSERT_TRUE(h.speakUntilDone());
    ASSERT_GE(h.kiosk->layout().options.size(), 4u);
    h.touch(h.kiosk->layout().options[3]);  // Cartão bloqueado
    h.step();
    EXPECT_EQ(h.kiosk->engine().currentNode(), "cartao_cpf");
}

TEST(Kiosk, ATouchWhileSpeakingStopsTheSpeechAndTheMouthClosesToRest) {
    Harness h;
    h.kiosk->display().simulateTouch(0.5, 0.3);
    ASSERT_TRUE(h.stepUntil([&] { return h.kiosk->speaking(); }, 5));
    h.stepUntil([] { return false; }, 0.5);
    ASSERT_TRUE(h.kiosk->speaking());
    EXPECT_NE(h.kiosk->lastFrame().mouth.image, nullptr) << "the mouth layer while speaking";
    h.touch(h.kiosk->layout().face);  // not a button: a barge-in
    h.step();
    EXPECT_EQ(h.stops, 1);
    EXPECT_NE(h.kiosk->lastFrame().mouth.image, nullptr) << "no snap: the mouth closes";
    ASSERT_TRUE(h.stepUntil([&] { return !h.kiosk->speaking(); }, 0.2));
    ASSERT_TRUE(h.stepUntil([&] { return h.kiosk->lastFrame().mouth.image == nullptr; }, 0.3))
        << "the base face's mouth at rest";
    EXPECT_EQ(h.kiosk->engine().currentNode(), "inicio") << "a barge-in answers, not moves";
    // the head nods where the speech stopped, then only sways: no nod for the phrases unsaid
    const double stoppedAt = h.now;
    double unsaid = 0;
    h.stepUntil(
        [&] {
            if (h.now - stoppedAt > 0.6 && h.kiosk->speaking() == false) {
                unsaid =
                    std::max(unsaid, std::abs(h.kiosk->headPose().dy - synth::idleSway(h.now).dy));
            }
            return false;
        },
        4);
    EXPECT_LT(unsaid, 0.001);
}

// `rosto say --play` (playWithFace) and the kiosk stop the same utterance at the same moment:
// the frames that close the mouth are the same frames. Both run on a clock of the test's own at
// 60 frames a second; the kiosk's frame for media time t + 1/60 is say --play's frame drawn at
// t for the refresh after.
TEST(Kiosk, ABargeInClosesTheMouthAsSayPlayDoes) {
    Harness h;
    h.kiosk->display().simulateTouch(0.5, 0.3);
    ASSERT_TRUE(h.stepUntil([&] { return h.kiosk->speaking(); }, 5));
    h.stepUntil([] { return false; }, 1.0);  // the kiosk's drawing lead has settled
    ASSERT_TRUE(h.kiosk->speaking());
    h.touch(h.kiosk->layout().face);
    h.step();  // the barge-in's own frame
    ASSERT_EQ(h.stops, 1);
    const double bargeInMs = h.audio->stoppedAt().count();  // the utterance time the touch stopped
    std::vector<synth::RgbaImage> kioskFrames;
    while (kioskFrames.size() < 60) {
        h.step();
        if (h.kiosk->lastFrame().mouth.image == nullptr) {
            break;
        }
        kioskFrames.push_back(*h.kiosk->lastFrame().mouth.image);
    }
    ASSERT_GE(kioskFrames.size(), 4u) << "the mouth closes over frames, not at once";
    ASSERT_LT(kioskFrames.size(), 60u) << "and comes to rest";

    const synth::Utterance& u = *h.kiosk->utterance();
    double fakeNow = 0;
    playback::WallClockAudio audio([&] { return core::Seconds(fakeNow); });
    playback::PlaybackOptions options;
    options.bargeInAt = core::Millis(bargeInMs - 0.5);
    std::vector<synth::RgbaImage> sayFrames;
    struct Collect : playback::FrameSink {
        std::vector<synth::RgbaImage>* frames = nullptr;
        double* now = nullptr;
        double from = 0;
        void present(const synth::RgbaImage& mouth) override {
            if (*now * 1000 > from) {
                frames->push_back(mouth);
            }
        }
    } sink;
    sink.frames = &sayFrames;
    sink.now = &fakeNow;
    sink.from = bargeInMs + 1;  // the frames drawn from the barge-in on
    playback::playWithFace(u, synth::buildVisemeTrack(u.phones, tables()), presenter(),
                           tables().restViseme(), audio, options, &sink,
                           {[&] { return core::Seconds(fakeNow); },
                            [&](core::Seconds until) { fakeNow = until.count(); }});
    ASSERT_FALSE(sayFrames.empty());
    EXPECT_NEAR(static_cast<double>(kioskFrames.size()), static_cast<double>(sayFrames.size()), 1);
    const auto difference = [](const synth::RgbaImage& a, const synth::RgbaImage& b) {
        double sum = 0;
        for (size_t i = 0; i < a.pixels.size(); ++i) {
            sum += std::abs(int(a.pixels[i]) - int(b.pixels[i]));
        }
        return sum / static_cast<double>(a.pixels.size());
    };
    const size_t n = std::min(kioskFrames.size(), sayFrames.size());
    for (size_t i = 0; i < n; ++i) {
        ASSERT_EQ(kioskFrames[i].pixels.size(), sayFrames[i].pixels.size());
        // The first is drawn by the kiosk for the end of the stop's fade (its lead has settled
        // near zero on this clock) and by say --play for the refresh after the stop: a few ms
        // apart, so only close. From the second on both follow the wall clock from the end of
        // the fade: the same frames.
        EXPECT_LT(difference(kioskFrames[i], sayFrames[i]), i == 0 ? 0.5 : 0.01)
            << "closing frame " << i;
    }
}

TEST(Kiosk, SilenceRepromptsAsksForMoreTimeThenResetsWithEverySlotCleared) {
    Harness h;  // banco: reprompt 12 s, more time 30 s, reset 60 s
    h.kiosk->display().simulateTouch(0.5, 0.3);
    h.step();
    ASSERT_TRUE(h.speakUntilDone());
    h.press("F1");  // Saldo: the account number
    h.step();
    ASSERT_TRUE(h.speakUntilDone());
    ASSERT_EQ(h.kiosk->engine().currentNode(), "conta_saldo");
    for (const char* digit : {"1", "2", "3", "4", "5", "6"}) {
        h.press(digit);
    }
    h.step();
    EXPECT_EQ(*h.kiosk->lastFrame().entry, "• • • • • •") << "a secret slot is masked";
    h.press("Enter");
    h.step();
    ASSERT_THAT(h.kiosk->lastFrame().caption, HasSubstr("•••56. Está correto?"));
    h.press("1");  // confirmed
    h.step();
    ASSERT_EQ(h.kiosk->engine().slots().count("conta"), 1u) << h.kiosk->lastFrame().caption;
    // on "mais": silence, a re-prompt, then "Precisa de mais tempo?" (never the node's fail,
    // which wrong answers reach), then the start, every slot cleared
    ASSERT_TRUE(h.speakUntilDone());
    ASSERT_EQ(h.kiosk->engine().currentNode(), "mais");
    double since = h.now;
    ASSERT_TRUE(h.stepUntil(
        [&] { return h.kiosk->said() == "Escolha uma opção, ou toque em Encerrar."; }, 20, 0.05));
    EXPECT_GE(h.now - since, 12);
    ASSERT_TRUE(h.stepUntil([&] { return h.kiosk->said() == "Precisa de mais tempo?"; }, 20, 0.05))
        << h.kiosk->said();
    EXPECT_NE(h.kiosk->engine().currentNode(), "despedida");
    ASSERT_TRUE(h.stepUntil([&] { return h.kiosk->engine().onWelcomeScreen(); }, 60, 0.05));
    EXPECT_TRUE(h.kiosk->engine().slots().empty());
    ASSERT_TRUE(h.stepUntil(
        [&] { return h.kiosk->lastFrame().caption == "Toque na tela para começar"; }, 20, 0.05));
    EXPECT_EQ(h.kiosk->passes(), 1);
    // the next customer types the account and says nothing at its read-back (asked again, never
    // failed): more time, then the reset
    ASSERT_TRUE(h.typeTheAccount("654321"));
    ASSERT_THAT(h.kiosk->lastFrame().caption, HasSubstr("Está correto?"));
    since = h.now;
    ASSERT_TRUE(h.stepUntil([&] { return h.kiosk->said() == "Precisa de mais tempo?"; }, 40, 0.05))
        << h.kiosk->engine().currentNode() << ": " << h.kiosk->said();
    const double askedAt = h.now;
    EXPECT_GE(askedAt - since, 24) << "the re-prompts come first";
    EXPECT_EQ(h.kiosk->lastFrame().caption, "Precisa de mais tempo?");
    EXPECT_EQ(h.kiosk->lastFrame().buttons[0].label, "Sim") << "answered by one touch or key";
    ASSERT_TRUE(h.stepUntil([&] { return h.kiosk->engine().onWelcomeScreen(); }, 60, 0.05));
    EXPECT_GE(h.now - askedAt, 20) << "at least 20 s to answer (WCAG 2.2.1)";
    EXPECT_EQ(h.kiosk->passes(), 2);
}

TEST(Kiosk, LipReadingModeEnlargesTheMouthSlowsTheSpeechAndEndsWithTheSession) {
    Harness h;
    h.kiosk->display().simulateTouch(0.5, 0.3);
    h.step();
    ASSERT_TRUE(h.speakUntilDone());
    const double normalMs = h.kiosk->utterance()->audioMs();
    const ui::Layout before = h.kiosk->layout();
    h.press("LipReading");
    h.press("Repeat");
    h.step();
    ASSERT_TRUE(h.stepUntil([&] { return h.kiosk->speaking(); }, 5));
    EXPECT_TRUE(h.kiosk->lipReading());
    const double slowMs = h.kiosk->utterance()->audioMs();
    EXPECT_GT(slowMs, normalMs * 1.2) << "the same sentence, slower";
    const ui::Layout& after = h.kiosk->layout();
    EXPECT_GT(after.faceScale * after.face.height / after.faceSource.height,
              before.faceScale * before.face.height / before.faceSource.height * 0.99);
    EXPECT_GT(after.faceScale, before.faceScale) << "the mouth larger on the screen";
    EXPECT_GT(after.captionFontPx, before.captionFontPx);
    ASSERT_TRUE(h.stepUntil([&] { return h.kiosk->engine().onWelcomeScreen(); }, 90, 0.05));
    EXPECT_FALSE(h.kiosk->lipReading()) << "the next customer starts in the usual mode";
}

// Issue 47: the head sways when silent and moves with the speech, within its bounds, over still
// shoulders; the screen shows the face composited with its layers and moved, as one picture.
// The lip-reading mode moves it less.
TEST(Kiosk, TheHeadSwaysWhenSilentAndMovesWithTheSpeechOverStillShoulders) {
    Harness h;
    const auto rowsEqual = [](const synth::RgbaImage& a, const synth::RgbaImage& b, int from,
                              int to) {
        int equal = 0;
        for (int y = from; y < to; ++y) {
            equal += std::equal(a.at(0, y), a.at(0, y) + a.width * 4, b.at(0, y));
        }
        return equal;
    };
    const auto within = [](const synth::HeadPose& p) {
        return std::abs(p.rotationDeg) <= synth::kHeadMaxRotationDeg &&
               std::abs(p.dx) <= synth::kHeadMaxShift && std::abs(p.dy) <= synth::kHeadMaxShift &&
               std::abs(p.scale - 1) <= synth::kHeadMaxScale;
    };
    std::vector<synth::RgbaImage> seconds;
    double quietTurn = 0;
    for (int i = 0; i < 60 * 6; ++i) {
        h.step();
        const ui::Frame& f = h.kiosk->lastFrame();
        ASSERT_NE(f.movedFace, nullptr);
        ASSERT_TRUE(within(h.kiosk->headPose()));
        quietTurn = std::max(quietTurn, std::abs(h.kiosk->headPose().rotationDeg));
        if (i % 120 == 0) {
            seconds.push_back(*f.movedFace);
        }
    }
    const synth::RgbaImage& still = *h.kiosk->lastFrame().face;
    ASSERT_EQ(seconds.front().width, still.width);
    const int top = still.height / 3, bottom = still.height * 19 / 20;
    EXPECT_LT(rowsEqual(seconds[0], seconds[2], 0, top), top / 2) << "the head sways";
    EXPECT_EQ(rowsEqual(seconds[0], still, bottom, still.height), still.height - bottom)
        << "the shoulders stay";
    EXPECT_GT(quietTurn, 0.05);

    h.kiosk->display().simulateTouch(0.5, 0.3);
    ASSERT_TRUE(h.stepUntil([&] { return h.kiosk->speaking(); }, 5));
    double speakingDip = 0;
    int mouths = 0;
    while (h.kiosk->speaking()) {
        h.step();
        ASSERT_TRUE(within(h.kiosk->headPose()));
        mouths += h.kiosk->lastFrame().mouth.image != nullptr;
        speakingDip = std::max(speakingDip, h.kiosk->headPose().dy);
    }
    EXPECT_GT(speakingDip, 0.004) << "a nod at a phrase's end";
    EXPECT_GT(mouths, 60) << "the mouth, laid on the face";

    h.press("LipReading");
    int quietFrames = 0;
    double spokeAt = h.now;
    for (int i = 0; i < 60 * 8; ++i) {
        h.step();
        spokeAt = h.kiosk->speaking() ? h.now : spokeAt;
        const double full = synth::idleSway(h.now).rotationDeg;
        if (h.now - spokeAt > 1.5 && std::abs(full) > 0.05) {  // the last nod is over
            ++quietFrames;
            const double ratio = h.kiosk->headPose().rotationDeg / full;
            EXPECT_GT(ratio, 0.1);
            EXPECT_LT(ratio, 0.6) << "a steadier face to read";
        }
    }
    EXPECT_TRUE(h.kiosk->lipReading());
    EXPECT_GT(quietFrames, 30);
}

// Issue 47: the face's expression follows the screen's mood, eased in and out: a smile on the
// welcome screen and at the greeting, attention once the next question waits.
TEST(Kiosk, TheFaceSmilesAtTheWelcomeAndAttendsWhileAQuestionWaits) {
    Harness h;
    h.stepUntil([] { return false; }, 1);
    EXPECT_EQ(h.kiosk->expression().smile, 1);
    EXPECT_EQ(h.kiosk->expression().attentive, 0);
    h.kiosk->display().simulateTouch(0.5, 0.3);
    h.step();
    ASSERT_TRUE(h.speakUntilDone());
    EXPECT_EQ(h.kiosk->expression().smile, 1) << "the greeting";
    h.touch(h.kiosk->layout().options[0]);  // Saldo: the account number is asked
    h.step();
    ASSERT_EQ(h.kiosk->shownReply().screen, dialogue::Reply::Screen::Input);
    h.step();
    const double halfway = h.kiosk->expression().attentive;
    EXPECT_GT(halfway, 0);
    EXPECT_LT(halfway, 0.5) << "eased in, not switched";
    h.stepUntil([] { return false; }, 0.5);
    EXPECT_EQ(h.kiosk->expression().attentive, 1);
    EXPECT_EQ(h.kiosk->expression().smile, 0);
}

// Issue 47: the eyes rest on the customer's face in small saccades, glance toward the panel a
// moment after its options appear, and come back; the picture's irises move with them.
TEST(Kiosk, TheEyesGlanceTowardTheOptionsWhenTheyAppearAndComeBack) {
    Harness h;
    const auto size = [](const synth::Gaze& g) { return std::hypot(g.x, g.y); };
    double widest = 0;
    std::set<std::pair<double, double>> fixations;
    for (int i = 0; i < 60 * 6; ++i) {
        h.step();
        widest = std::max(widest, size(h.kiosk->gaze()));
        fixations.insert({h.kiosk->gaze().x, h.kiosk->gaze().y});
    }
    EXPECT_GT(fixations.size(), 3u) << "saccades between fixations";
    EXPECT_LE(widest, 0.05) << "on the customer's face";
    EXPECT_GT(widest, 0.01);

    h.kiosk->display().simulateTouch(0.5, 0.3);
    ASSERT_TRUE(h.stepUntil(
        [&] { return h.kiosk->shownReply().screen == dialogue::Reply::Screen::Menu; }, 5));
    const double appeared = h.now;
    const ui::Rect& panel = h.kiosk->layout().panel;
    const ui::Rect& face = h.kiosk->layout().face;
    const double towardX = panel.x + panel.width / 2.0 - (face.x + face.width / 2.0);
    ASSERT_GT(std::abs(towardX), face.width / 2.0) << "banco's panel is beside the face";
    synth::Gaze farthest;
    double farthestAt = 0;
    while (h.now < appeared + 1.2) {
        h.step();
        if (size(h.kiosk->gaze()) > size(farthest)) {
            farthest = h.kiosk->gaze();
            farthestAt = h.now;
        }
    }
    EXPECT_GT(size(farthest), 0.08) << "a glance, wider than any look at the customer";
    EXPECT_GT(farthest.x * towardX, 0) << "toward the panel";
    EXPECT_GE(farthestAt - appeared, synth::GazePath::kGlanceLatencyS - 0.02);
    h.stepUntil([] { return false; }, 1.5);
    EXPECT_LE(size(h.kiosk->gaze()), 0.05) << "back on the customer";
}

// head_motion and expressions off: the still face and its layers, as before the head moved.
TEST(Kiosk, WithHeadMotionAndExpressionsOffTheFaceIsAsBefore) {
    KioskOptions options;
    options.headMotion = false;
    options.expressions = false;
    Harness h("banco.yaml", 1920, 1080, options);
    h.kiosk->display().simulateTouch(0.5, 0.3);
    ASSERT_TRUE(h.stepUntil([&] { return h.kiosk->speaking(); }, 5));
    int mouths = 0;
    while (h.kiosk->speaking()) {
        h.step();
        EXPECT_EQ(h.kiosk->lastFrame().movedFace, nullptr);
        EXPECT_TRUE(h.kiosk->headPose().still());
        EXPECT_TRUE(h.kiosk->expression().neutral());
        EXPECT_TRUE(h.kiosk->gaze().ahead());
        mouths += h.kiosk->lastFrame().mouth.image != nullptr;
    }
    EXPECT_GT(mouths, 60);
}

TEST(Kiosk, TheFaceIsAliveAtRestAndTheCaptionFollowsTheVoice) {
    Harness h;
    int blinks = 0;
    bool wasClosed = false;
    double lowest = 2;
    double highest = 0;
    for (int i = 0; i < 60 * 12; ++i) {  // twelve seconds on the welcome screen
        h.step();
        const ui::Frame& f = h.kiosk->lastFrame();
        const bool closed = f.eyes.image != nullptr;
        blinks += closed && !wasClosed ? 1 : 0;
        wasClosed = closed;
        lowest = std::min(lowest, f.faceZoom);
        highest = std::max(highest, f.faceZoom);
        EXPECT_EQ(f.mouth.image, nullptr);
    }
    EXPECT_GE(blinks, 2) << "a blink every 3-6 s";
    EXPECT_LE(blinks, 4);
    EXPECT_GT(highest - lowest, 0.002) << "breathing";
    h.kiosk->display().simulateTouch(0.5, 0.3);
    ASSERT_TRUE(h.stepUntil([&] { return h.kiosk->speaking(); }, 5));
    std::vector<size_t> lit;
    std::set<unsigned long> mouths;
    while (h.kiosk->speaking()) {
        h.step();
        const ui::Frame& f = h.kiosk->lastFrame();
        if (f.mouth.image != nullptr) {
            mouths.insert(f.mouth.version);
        }
        if (f.highlightLength > 0 && (lit.empty() || lit.back() != f.highlightOffset)) {
            lit.push_back(f.highlightOffset);
        }
    }
    EXPECT_GT(mouths.size(), 60u) << "a new mouth every frame of a 3 s sentence";
    ASSERT_GE(lit.size(), 8u) << "the lit word moves through the sentence";
    EXPECT_TRUE(std::is_sorted(lit.begin(), lit.end()));
}

// Nobody there: the invitation is spoken now and then, never every few seconds.
TEST(Kiosk, TheWelcomeScreenInvitesNowAndThen) {
    Harness h("banco.yaml", 1024, 768);
    std::vector<double> spokenAt;
    int seen = 0;
    h.stepUntil(
        [&] {
            if (h.kiosk->utterances() > seen) {
                seen = h.kiosk->utterances();
                spokenAt.push_back(h.now);
            }
            return false;
        },
        400, 0.1);
    ASSERT_GE(spokenAt.size(), 2u) << "in almost seven minutes";
    EXPECT_LE(spokenAt.size(), 4u);
    EXPECT_EQ(h.kiosk->said(), "Toque na tela para começar. " + test::shippedWording().spokenOffer)
        << "and how the voice can guide a customer who cannot see";
    EXPECT_EQ(h.kiosk->lastFrame().caption, "Toque na tela para começar") << "shown: one line";
    for (size_t i = 1; i < spokenAt.size(); ++i) {
        EXPECT_GE(spokenAt[i] - spokenAt[i - 1], 90) << "never every few seconds";
    }
    EXPECT_TRUE(h.kiosk->engine().onWelcomeScreen());
}

TEST(Kiosk, VolumeKeysAndButtonsStepTheGainWithinItsRange) {
    Harness h;
    h.step();
    EXPECT_DOUBLE_EQ(h.gain, volumeGain(kDefaultVolumeLevel));
    for (int i = 0; i < 10; ++i) {
        h.press("VolumeDown");
    }
    h.step();
    EXPECT_EQ(h.kiosk->volumeLevel(), 1);
    EXPECT_NEAR(h.gain, std::pow(10, -21.0 / 20), 1e-9);
    h.touch(h.kiosk->layout().volumeUp);
    h.step();
    EXPECT_EQ(h.kiosk->volumeLevel(), 2);
    EXPECT_TRUE(h.kiosk->engine().onWelcomeScreen()) << "the volume button is not an arrival";
    EXPECT_DOUBLE_EQ(volumeGain(kVolumeLevels), 1.0);
}

// Each terminal's screen: the face drawn and moving, the caption drawn, every button on the
// screen, clear of the face and the captions, its label fitting.
TEST(Kiosk, EveryLayoutShowsAMovingFaceCaptionsAndButtonsThatFit) {
    struct Size {
        int w, h;
    };
    for (const Size s : {Size{1080, 1920}, Size{1920, 1080}, Size{1024, 768}, Size{1280, 1024}}) {
        SCOPED_TRACE(std::to_string(s.w) + "x" + std::to_string(s.h));
        Harness h("banco.yaml", s.w, s.h);
        h.kiosk->display().simulateTouch(0.5, 0.3);
        ASSERT_TRUE(h.stepUntil([&] { return h.kiosk->speaking(); }, 5));
        test::TempDir dir;
        std::vector<synth::RgbaImage> shots;
        for (int i = 0; i < 2; ++i) {
            h.stepUntil([] { return false; }, 0.4);
            const auto file = dir.path() / ("shot" + std::to_string(i) + ".png");
            h.kiosk->display().saveScreenshot(file);
            shots.push_back(synth::readPngRgba(file));
        }
        const ui::Frame& f = h.kiosk->lastFrame();
        const ui::Rect screen{0, 0, s.w, s.h};
        ASSERT_EQ(shots[0].width, s.w);
        // the mouth region differs between the two moments; the face is not the backdrop
        const ui::Rect& face = f.faceRect;
        long changed = 0;
        long notBackdrop = 0;
        for (int y = face.y; y < face.bottom(); y += 2) {
            for (int x = face.x; x < face.right(); x += 2) {
                const uint8_t* a = shots[0].at(x, y);
                const uint8_t* b = shots[1].at(x, y);
                changed += std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) > 30 ? 1 : 0;
                notBackdrop += std::abs(a[0] - 0xE6) + std::abs(a[1] - 0xE8) > 30 ? 1 : 0;
            }
        }
        EXPECT_GT(changed, 50) << "the mouth moved";
        EXPECT_GT(notBackdrop, face.width * face.height / 8) << "a face is drawn";
        long ink = 0;
        const ui::Rect& c = f.captionRect;
        for (int y = c.y + 4; y < c.bottom() - 4; ++y) {
            for (int x = c.x + 4; x < c.right() - 4; ++x) {
                ink += shots[1].at(x, y)[0] > 128 ? 1 : 0;  // white letters on the dark band
            }
        }
        EXPECT_GT(ink, 500) << "the caption is written";
        EXPECT_GE(f.buttons.size(), 9u) << "five options and the attendant's four";
        for (const auto& b : f.buttons) {
            EXPECT_TRUE(screen.contains(b.rect)) << b.label;
            EXPECT_FALSE(b.rect.overlaps(f.faceRect)) << b.label;
            EXPECT_FALSE(b.rect.overlaps(f.captionRect)) << b.label;
            const auto lines = h.kiosk->display().labelLines(b, f.textFontPx);
            EXPECT_LE(lines.size(), 2u) << b.label;
            for (const auto& line : lines) {
                EXPECT_LE(h.kiosk->display().textWidth(line, f.textFontPx), b.rect.width)
                    << b.label;
            }
        }
    }
}

// Unattended: the demo customer goes through the script and ends on the welcome screen.
TEST(Kiosk, DemoPassesEndOnTheWelcomeScreen) {
    KioskOptions o;
    o.demo = true;
    o.passes = 1;
    Harness h("clinica.yaml", 1024, 768, o);
    bool running = true;
    for (int i = 0; i < 20000 && running; ++i) {
        running = h.step(0.05);
    }
    EXPECT_FALSE(running) << "one pass within " << h.now << " s";
    EXPECT_EQ(h.kiosk->passes(), 1);
    EXPECT_GE(h.kiosk->utterances(), 5);
    EXPECT_TRUE(h.warnings.empty()) << h.warnings.front();
}

TEST(Kiosk, WarnsOfCharactersTheScreensFontCannotDraw) {
    test::TempDir dir;
    const auto file = dir.path() / "emoji.yaml";
    std::ofstream(file) << "start: inicio\nnodes:\n  inicio:\n    say: \"Olá!\"\n"
                           "    options:\n      - { key: 1, label: \"Sair 中\", next: fim }\n"
                           "  fim:\n    end: true\n    say: \"Tchau.\"\n";
    dialogue::LoadResult loaded = dialogue::loadScript(file);
    ASSERT_TRUE(loaded.script) << (loaded.diagnostics.empty() ? ""
                                                              : loaded.diagnostics[0].format());
    ::setenv("SDL_VIDEODRIVER", "dummy", 1);
    ui::Display::Options screen;
    screen.width = 640;
    screen.height = 480;
    ui::Display display(screen);
    playback::WallClockAudio audio;
    KioskDependencies in;
    in.display = &display;
    in.audio = &audio;
    in.script = &*loaded.script;
    in.wording = &test::shippedWording();
    in.base = &presenter();
    in.tables = &tables();
    in.makeSpeech = [](bool) { return std::make_unique<espeak::EspeakSpeech>(test::speech()); };
    std::vector<std::string> warnings;
    in.warn = [&](const std::string& w) { warnings.push_back(w); };
    Kiosk k(in, KioskOptions{});
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_THAT(warnings[0], HasSubstr("emoji.yaml:6:"));
    EXPECT_THAT(warnings[0], HasSubstr("Sair 中"));
}

// No sound card (or a lost one): the customer still gets the face and the captions, and the
// log gets one warning, not one per sentence.
TEST(Kiosk, WithoutASoundCardTheSessionGoesOnWithCaptionsAndOneWarning) {
    test::TempDir dir;
    test::useNoSoundCard(dir);
    Harness h("banco.yaml", 1920, 1080, {}, true);
    h.kiosk->display().simulateTouch(0.5, 0.3);
    ASSERT_TRUE(h.stepUntil([&] { return h.kiosk->speaking(); }, 5));
    EXPECT_THAT(h.kiosk->lastFrame().caption, HasSubstr("Eu sou a Ana"));
    // the player's time is the wall clock's here: the sentence takes its real seconds
    for (int i = 0; i < 2000 && h.kiosk->speaking(); ++i) {
        h.step();
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ASSERT_FALSE(h.kiosk->speaking());
    h.press("F2");
    h.step();
    ASSERT_TRUE(h.stepUntil([&] { return h.kiosk->speaking(); }, 5));
    EXPECT_EQ(h.kiosk->engine().currentNode(), "conta_extrato");
    ASSERT_EQ(h.warnings.size(), 1u);
    EXPECT_THAT(h.warnings[0], HasSubstr("no output device"));
}

// The operator's log: the session's course in one-line records, and nothing of what the customer
// typed or was read back to them.
TEST(Kiosk, TheLogRecordsTheSessionButNeverWhatTheCustomerTyped) {
    Harness h;
    h.kiosk->display().simulateTouch(0.5, 0.3);
    h.step();
    ASSERT_TRUE(h.speakUntilDone());
    h.press("F1");  // Saldo: the account number, a secret slot
    h.step();
    ASSERT_TRUE(h.speakUntilDone());
    for (const char* digit : {"9", "0", "7", "5", "3", "1"}) {
        h.press(digit);
    }
    h.step();
    h.press("Enter");
    h.step();
    ASSERT_TRUE(h.speakUntilDone());
    std::vector<std::string> said = {h.kiosk->said()};  // "... terminado em 3 1. Está correto?"
    h.press("1");
    h.step();
    ASSERT_TRUE(h.speakUntilDone());
    said.push_back(h.kiosk->said());
    // nobody answers on "mais": a re-prompt, "Precisa de mais tempo?", then back to the start
    ASSERT_TRUE(h.stepUntil([&] { return h.kiosk->engine().onWelcomeScreen(); }, 90, 0.05));
    ASSERT_TRUE(h.stepUntil([&] { return h.kiosk->passes() == 1; }, 20, 0.05));

    std::string all;
    for (const auto& line : h.log) {
        EXPECT_EQ(line.find('\n'), std::string::npos) << "one line per record: " << line;
        all += line + "\n";
    }
    EXPECT_THAT(all, HasSubstr("utterance 1 at node "));
    EXPECT_THAT(all, HasSubstr("at node conta_saldo: "));
    EXPECT_THAT(all, HasSubstr("ms of audio, first frame "));
    EXPECT_THAT(all, HasSubstr("no answer at node mais"));
    EXPECT_THAT(all, HasSubstr("customer session ended"));
    for (const std::string secret : {"907531", "07531", "7531", "3 1", "•", "três", "um."}) {
        EXPECT_EQ(all.find(secret), std::string::npos) << "'" << secret << "' in the log:\n" << all;
    }
    for (const auto& text : said) {
        ASSERT_FALSE(text.empty());
        EXPECT_EQ(all.find(text), std::string::npos) << "said text in the log: " << text;
    }
}

TEST(Kiosk, AStopRequestEndsTheLoopAtTheNextFrameAndEveryFrameIsAHeartbeat) {
    Harness h;
    h.kiosk->display().simulateTouch(0.5, 0.3);
    for (int i = 0; i < 30; ++i) {
        ASSERT_TRUE(h.step());
    }
    const int beats = h.heartbeats;
    EXPECT_GE(beats, 30);  // one per frame shown (more while the speech was being made)
    h.stopNow = true;
    EXPECT_FALSE(h.step()) << "a SIGTERM ends the session at the next frame";
    EXPECT_EQ(h.heartbeats, beats + 1);
    EXPECT_THAT(h.log.back(), HasSubstr("stop requested"));
}

TEST(Kiosk, TheOperatorsVolumeIsTheOneAtStart) {
    KioskOptions o;
    o.volumeLevel = 3;
    Harness h("banco.yaml", 1280, 720, o);
    h.step();
    EXPECT_EQ(h.kiosk->volumeLevel(), 3);
    EXPECT_DOUBLE_EQ(h.gain, volumeGain(3));
}

}  // namespace
}  // namespace rosto::kiosk
