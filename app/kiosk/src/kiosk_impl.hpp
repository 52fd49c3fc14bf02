#pragma once

// The kiosk's state, shared by its parts: kiosk.cpp (the frame loop), kiosk_input.cpp (what the
// customer does), kiosk_speech.cpp (what the attendant says and when) and kiosk_screen.cpp
// (what the screen shows).

#include <fstream>
#include <memory>
#include <optional>
#include <random>
#include <set>
#include <string>

#include "controls.hpp"
#include "customer_session.hpp"
#include "demo_customer.hpp"
#include "fleet_figures.hpp"
#include "frame_stats.hpp"
#include "idle_life.hpp"
#include "playing_speech.hpp"
#include "rosto/core/frame_rate.hpp"
#include "rosto/dialogue/secret.hpp"
#include "rosto/kiosk/kiosk.hpp"
#include "rosto/playback/speech_in_sync.hpp"
#include "rosto/synth/expression.hpp"
#include "rosto/synth/gaze.hpp"
#include "rosto/synth/head_motion.hpp"
#include "rosto/ui/display.hpp"
#include "rosto/ui/layout.hpp"
#include "session_recording.hpp"
#include "speech_worker.hpp"

namespace rosto::kiosk {

// The kiosk's times are durations since its start, so that seconds and milliseconds cannot be
// taken for each other.
// The attract screen's first invitation, after start and after each customer.
inline constexpr core::Seconds kFirstInvitation{45};
// The head's motion in the lip-reading mode, and the share of an expression the mouth takes
// there: a steadier face to read.
inline constexpr double kLipReadingHeadMotion = 0.35;

struct Kiosk::Impl {
    Impl(const KioskDependencies& inputs, const KioskOptions& options);

    core::Seconds now() const { return in.clock() - start; }
    bool speakingNow() const { return speech.speakingNow(); }
    bool quiet() const { return !speakingNow() && !pending; }

    // the frame, in its order (kiosk.cpp)
    void advanceDialogue(core::Seconds t);
    void startCall(const dialogue::Reply& r, core::Seconds t);
    void collectAnswer(core::Seconds t);
    void collectCancels(core::Seconds t);
    void writeFleetFigures(core::Seconds t, bool now);
    void present();
    void measureShown(core::Seconds shown);
    void paceAndTime();
    bool keepsRunning();

    // what the customer does (kiosk_input.cpp)
    void onEvent(const ui::InputEvent& e, core::Seconds t);
    void onTouch(int x, int y, core::Seconds t);
    void onKey(ui::Key key, core::Seconds t);
    void onLetter(char letter, core::Seconds t);
    void act(const Control& c, core::Seconds t);
    void type(char c, core::Seconds t, bool touched = false);
    void correct(core::Seconds t);
    void confirmTyped(core::Seconds t);
    void customerDid(dialogue::Event::Kind kind, const std::string& value, core::Seconds t);
    void choose(size_t i, core::Seconds t);
    void toggleLipReading(core::Seconds t);
    void demo(core::Seconds t);

    // what the attendant says (kiosk_speech.cpp)
    void apply(const dialogue::Reply& r, core::Seconds t);
    void say(const std::string& text, core::Seconds t, bool personal = false);
    void stopSpeech();
    void forgetCustomer();
    void endSession(core::Seconds t);
    void prefetchAfter(const dialogue::Reply& r, core::Seconds t);
    void attract(core::Seconds t);
    void startReadySpeech();
    void play(std::shared_ptr<const synth::Utterance> u, core::Seconds decided, bool personal,
              const std::string& text);
    void noteHeardAll();
    void recordUtteranceHeard();
    void setVolume(int level);

    // spoken navigation (kiosk_spoken.cpp)
    std::string screenSpoken(const dialogue::Reply& r) const;
    static std::string sentenceAfter(const std::string& text, const std::string& next);
    dialogue::Reply spokenAsShown(dialogue::Reply r) const;
    void toggleSpokenNavigation(core::Seconds t);
    void toggleCurtain(core::Seconds t);
    void sayHelp(core::Seconds t);
    void echoTyped(char c, bool touched);

    // what the screen shows (kiosk_screen.cpp)
    void updateFace(core::Seconds t);
    void compose(core::Seconds t);
    void screenshotOfScreen();
    void warnAboutMissingGlyphs();

    // One line for the operator's log (not the MP4 of `o.record`).
    void log(const std::string& line) const {
        if (in.log) {
            in.log(line);
        }
    }
    // The screen shown, by its node's name ("welcome" before a customer), for logs and files.
    std::string screenName() const { return reply.node.empty() ? "welcome" : reply.node; }

    KioskDependencies in;
    KioskOptions o;
    ui::Display& display;
    playback::AudioClock& player;
    ui::Screen screen;
    // a frame each refresh of the display, as it reports its rate when the kiosk starts
    core::Seconds framePeriod;
    std::optional<synth::ImageBase> drawn;  // the drawn presenter at the size it is shown
    const synth::ImageBase* base = nullptr;
    dialogue::Engine engine;
    std::unique_ptr<dialogue::Host> dataHost;  // the demo data's answers, when no host is given
    dialogue::Host* host = nullptr;
    // the call under way: its engine id, when it started, and the host's handle of it
    struct Calling {
        dialogue::HostRequest request;  // as sent: its cancel names the same call
        std::uint64_t id = 0;
        std::string service;
        core::Seconds startedAt{0};
        std::unique_ptr<dialogue::PendingCall> handle;
        std::optional<dialogue::HostAnswer> answer;  // arrived, taken once the attendant is quiet
        core::Seconds answeredAt{0};
        std::set<std::string> outcomes;  // the ways the node has: the fleet's labels
    };
    std::optional<Calling> calling;
    // the host told of calls given up; its answers are logged as they come
    struct Cancelling {
        std::string service;
        std::unique_ptr<dialogue::PendingCall> handle;
        core::Seconds since{0};
    };
    std::vector<Cancelling> cancelling;
    // The host told that `call` is given up; its answer is collected with the others.
    void tellHostGivenUp(const Calling& call, dialogue::CancelReason reason, core::Seconds t);
    playback::SpeechInSync sync;
    PlayingSpeech speech{sync};
    SpeechWorker worker;
    IdleLife idle;
    core::Seconds start{0};

    dialogue::Reply reply;  // what the screen shows
    CustomerSession customer;

    // speech: waiting for the worker, then playing
    struct Pending {
        std::string text;
        bool slow = false;
        core::Seconds decidedAt{0};
        bool personal = false;
    };
    std::optional<Pending> pending;
    std::optional<core::Millis> pose;  // the utterance time the mouth shows in this frame

    // the face
    synth::RgbaImage mouth;
    unsigned long mouthVersion = 0;
    // The head's motion (o.headMotion) and the expressions (o.expressions): the face composited
    // here, its expression laid on and its head moved, shown as one picture; the motion is the
    // current utterance's (speech.count()), the expression the screen's mood's.
    void liveFace(core::Seconds t);
    void updateHeadPose(core::Seconds t);
    void updateExpression(core::Seconds t);
    synth::ExpressionBlend expression;  // towards the shown screen's mood (set by apply())
    synth::Expression shownExpression, movedExpression;
    synth::RgbaImage expressedFace;
    synth::HeadFrame headFrame;
    std::optional<synth::HeadMotion> headMotion;
    int headMotionOf = -1;
    double headMotionAmplitude = -1;
    bool headMotionStopped = false;  // cut at a barge-in
    synth::HeadPose headPose;        // the frame's
    synth::HeadPose movedPose;       // the pose movedFace shows, with these layers:
    std::optional<std::pair<unsigned long, bool>> movedLayers;  // mouthVersion (0: none), blink
    // the eyes (with o.headMotion): fixations on the customer, a glance at the panel when
    // options or an entry appear (due from apply(), taken once the controls are laid out)
    void updateGaze(core::Seconds t);
    synth::EyeMap eyeMap;
    synth::GazePath gaze;
    synth::Gaze shownGaze, movedGaze;
    bool glanceDue = false;
    synth::RgbaImage stillFace, movedFace;
    unsigned long movedFaceVersion = 1;
    std::unique_ptr<std::ofstream> headLog;  // o.headLog

    ui::Layout layout;
    std::vector<Control> controls;  // what the screen shown offers, where
    ui::Frame frame;
    // the control under the finger shows pressed for a moment; the demo's touches are marked
    std::pair<int, int> pressedAt{-1, -1};
    std::optional<core::Seconds> previousTouchAt;  // the last touch on the glass: the debounce
    core::Seconds pressedUntil{0};
    core::Seconds touchMarkUntil{0};

    // the attract screen, the demo, the passes
    core::Seconds nextInvitationAt{0};
    std::mt19937 random{7};
    DemoCustomer demoCustomer;
    core::Seconds replyAt{0};
    int passes = 0;  // customers served

    // recording and screenshots
    std::unique_ptr<SessionRecording> recording;
    std::string screenshotOfNode;  // the screen already saved
    int screenshots = 0;

    FrameStats stats;
    FleetFigures fleet;
    core::Seconds nextFiguresAt{0};
    core::Seconds previousFrame{0};
    bool running = true;
};

}  // namespace rosto::kiosk
