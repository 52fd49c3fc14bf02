#include "rosto/kiosk/kiosk.hpp"

#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <ostream>
#include <random>
#include <thread>

#include "demo_customer.hpp"
#include "frame_stats.hpp"
#include "idle_life.hpp"
#include "rosto/audio_output/portaudio_player.hpp"
#include "rosto/dialogue/format.hpp"
#include "rosto/synth/renderer.hpp"
#include "rosto/synth/viseme_track.hpp"
#include "rosto/ui/display.hpp"
#include "rosto/ui/layout.hpp"
#include "session_recording.hpp"
#include "speech_worker.hpp"

namespace rosto::kiosk {

namespace {

constexpr double kFramePeriodS = 1.0 / 60;
using dialogue::kInvitation;
// The attract screen speaks its invitation now and then, never every few seconds.
constexpr double kFirstInvitationS = 45;
constexpr double kInvitationEveryS = 150;
constexpr size_t kMaxTyped = 32;
constexpr double kGoodbyeStaysS = 3;  // the last message stays after it is spoken

std::unique_ptr<playback::AudioClock> portAudio(const KioskInputs& in) {
    auto player = std::make_unique<audio_output::PortAudioPlayer>(in.warn);
    player->prepare(in.sampleRate);
    return player;
}

}  // namespace

double volumeGain(int level) {
    const int l = std::clamp(level, 1, kVolumeLevels);
    return std::pow(10.0, -3.0 * (kVolumeLevels - l) / 20);
}

struct Kiosk::Impl {
    Impl(const KioskInputs& inputs, const KioskOptions& options);

    double now() const { return in.clock() - start; }
    bool speakingNow() const { return speaking != nullptr && !heardAll; }
    void apply(const dialogue::Reply& r, double t);
    void say(const std::string& text, double t, bool personal = false);
    void forgetCustomer();
    void stopSpeech();
    void prefetchAfter(const dialogue::Reply& r, double t);
    void onEvent(const ui::InputEvent& e, double t);
    void customer(dialogue::Event::Kind kind, const std::string& value, double t);
    void demo(double t);
    void attract(double t);
    void startReadySpeech();
    void updateFace(double t);
    void compose();
    void screenshotOfScreen();
    void setVolume(int level);
    void warnAboutMissingGlyphs();
    void record(const std::string& line) const {
        if (in.log) {
            in.log(line);
        }
    }
    void recordUtteranceHeard();
    // The screen shown, by its node's name ("welcome" before a customer), for logs and files.
    std::string screenName() const { return reply.node.empty() ? "welcome" : reply.node; }

    KioskInputs in;
    KioskOptions o;
    ui::Display display;
    ui::Screen screen;
    std::optional<synth::ImageBase> drawn;  // the drawn presenter at the size it is shown
    const synth::ImageBase* base = nullptr;
    std::unique_ptr<playback::AudioClock> player;
    dialogue::Engine engine;
    synth::Renderer renderer;
    SpeechWorker worker;
    IdleLife idle;
    double start = 0;

    dialogue::Reply reply;         // what the screen shows
    dialogue::SecretString typed;  // what the customer is typing, not yet sent
    bool lipReading = false;
    int volume = kDefaultVolumeLevel;
    int startVolume = kDefaultVolumeLevel;  // the operator's, again after each customer

    // speech: waiting for the worker, then playing
    struct Pending {
        std::string text;
        bool slow = false;
        double decidedAt = 0;
        bool personal = false;
    };
    std::optional<Pending> pending;
    std::shared_ptr<const synth::Utterance> speaking;
    synth::VisemeTrack track;
    bool heardAll = true;
    bool promptHeardReported = true;
    double decidedAt = 0;
    bool awaitingFirstFrame = false;
    // this utterance's figures, for its log record (kept as sums: a kiosk runs for months)
    double avSumMs = 0, avWorstMs = 0, firstFrameMs = 0;
    long avFrames = 0;
    std::string utteranceNode;     // the node whose words are being said
    std::optional<double> poseMs;  // the utterance time the mouth shows in this frame
    double leadMs = 8;             // how long drawing a frame takes, smoothed
    std::string said;
    bool saidPersonal = false;
    int utterances = 0;

    // the face
    synth::RgbaImage mouth;
    unsigned long mouthVersion = 0;

    ui::Layout layout;
    ui::Frame frame;

    // the attract screen, the demo, the passes
    double nextInvitationAt = kFirstInvitationS;
    std::mt19937 random{7};
    DemoCustomer demoCustomer;
    double replyAt = 0;
    bool servingCustomer = false;
    int passes = 0;

    // recording and screenshots
    std::unique_ptr<SessionRecording> recording;
    std::string screenshotOfNode;  // the screen already saved
    int screenshots = 0;

    FrameStats stats;
    double previousFrame = 0;
    bool running = true;
};

namespace {

// A drawn presenter is drawn again at the size a menu screen shows it rather than enlarged as a
// bitmap (the lip-reading mode's closer view enlarges that a little); a photograph is used as it
// is.
std::optional<synth::ImageBase> drawnToFit(const KioskInputs& in, const ui::Screen& screen) {
    if (!in.drawBaseAt) {
        return std::nullopt;
    }
    ui::LayoutRequest request;
    request.screen = screen;
    request.faceWidth = in.base->face.width;
    request.faceHeight = in.base->face.height;
    request.options = 5;
    const double scale = ui::layOut(request).faceScale;
    if (scale <= 1.05) {
        return std::nullopt;
    }
    std::optional<synth::ImageBase> drawn = in.drawBaseAt(scale);
    ::malloc_trim(0);  // the drawing's full-size canvases are gone: give their memory back
    return drawn;
}

ui::Display::Options displayOptions(const KioskOptions& o) {
    ui::Display::Options d;
    d.width = o.width;
    d.height = o.height;
    // full screen for customers: locked; a window, or the demo, is a developer's or a showroom's
    d.lockedDown = !o.demo && (o.width <= 0 || o.height <= 0);
    return d;
}
}  // namespace

Kiosk::Impl::Impl(const KioskInputs& inputs, const KioskOptions& options)
    : in(inputs),
      o(options),
      display(displayOptions(options)),
      screen(display.screen()),
      drawn(drawnToFit(inputs, screen)),
      base(drawn ? &*drawn : inputs.base),
      player(in.makeAudio ? in.makeAudio() : portAudio(in)),
      engine(*in.script,
             [hour = options.hour] { return hour >= 0 ? hour : dialogue::terminalHour(); }),
      renderer(*base),
      worker(in.makeSpeech, in.warn),
      demoCustomer(*in.script) {
    start = in.clock();
    reply.caption = kInvitation;
    if (o.volumeLevel > 0) {
        startVolume = std::clamp(o.volumeLevel, 1, kVolumeLevels);
    }
    setVolume(startVolume);
    if (!o.record.empty()) {
        recording = std::make_unique<SessionRecording>(o.record, screen.width, screen.height,
                                                       in.sampleRate);
    }
    if (!o.screenshotDir.empty()) {
        std::filesystem::create_directories(o.screenshotDir);
    }
    warnAboutMissingGlyphs();
    // the first customer's greeting is ready before anyone touches the screen
    prefetchAfter(reply, 0);
}

// A character the font cannot draw (an emoji pasted into a label) would show as a box: the
// operator hears of it at start, with the place in the script.
void Kiosk::Impl::warnAboutMissingGlyphs() {
    if (!in.warn) {
        return;
    }
    const auto check = [&](const std::string& text, const dialogue::Position& at) {
        if (!display.fontHas(text)) {
            in.warn(at.file + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) +
                    ": the screen's font cannot draw every character of \"" + text +
                    "\"; they will show as boxes");
        }
    };
    for (const auto& n : in.script->nodes) {
        for (size_t i = 0; i < n.say.alternatives.size(); ++i) {
            check(n.say.alternatives[i], i < n.say.at.size() ? n.say.at[i] : n.at);
        }
        for (const auto& option : n.options) {
            check(option.label, option.at);
        }
    }
}

void Kiosk::Impl::setVolume(int level) {
    volume = std::clamp(level, 1, kVolumeLevels);
    player->setVolume(volumeGain(volume));
}

void Kiosk::Impl::stopSpeech() {
    if (speakingNow()) {
        player->stop();
    }
    pending.reset();
}

void Kiosk::Impl::say(const std::string& text, double t, bool personal) {
    stopSpeech();
    pending = Pending{text, lipReading, t, personal};
    worker.request(text, lipReading, personal);
}

// The end of a customer's session: nothing of them stays in the kiosk for the next one to see,
// hear or find in memory (what they typed, the speech that said their values back, the words
// on the screen are the welcome screen's).
void Kiosk::Impl::forgetCustomer() {
    dialogue::wipe(typed);
    worker.forgetPersonal();
    if (saidPersonal) {
        dialogue::wipe(said);
        saidPersonal = false;
        if (speaking && heardAll) {
            speaking.reset();
        }
    }
    if (pending && pending->personal) {
        pending.reset();
    }
}

// The replies the customer's next action can bring, made while this one plays: a copy of the
// engine is asked, so the guess is exactly what the engine will say (slots, alternatives).
void Kiosk::Impl::prefetchAfter(const dialogue::Reply& r, double t) {
    std::vector<SpeechWorker::Text> texts;
    const auto ask = [&](const dialogue::Event& e) {
        dialogue::Engine probe = engine;
        const dialogue::Reply next = probe.handle(e, t);
        texts.push_back({next.say, next.personal});
    };
    if (engine.onWelcomeScreen()) {
        ask({dialogue::Event::Kind::Arrive, ""});
    }
    for (const auto& c : r.choices) {
        ask({dialogue::Event::Kind::Key, c.key});
    }
    if (reply.input && reply.choices.empty() && !typed.empty()) {
        ask({dialogue::Event::Kind::Input, dialogue::fromSecret(typed)});  // should Enter come now
    }
    if (const auto due = engine.nextDeadline()) {
        dialogue::Engine probe = engine;
        if (const auto later = probe.tick(*due)) {
            texts.push_back({later->say, later->personal});
        }
    }
    worker.prefetch(texts, lipReading);
}

void Kiosk::Impl::apply(const dialogue::Reply& r, double t) {
    if (r.stopSpeech) {
        stopSpeech();
    }
    if (r.node != reply.node || r.screen != reply.screen) {
        dialogue::wipe(typed);
    }
    if (r.slotsCleared) {
        forgetCustomer();
    }
    reply = r;
    replyAt = t;
    if (r.screen == dialogue::Reply::Screen::Welcome && r.caption.empty()) {
        reply.caption = kInvitation;
    }
    if (engine.onWelcomeScreen()) {
        if (servingCustomer) {  // the session is over: its settings go with it
            servingCustomer = false;
            ++passes;
            lipReading = false;
            setVolume(startVolume);
            record("customer session ended at node " + reply.node + "; passes " +
                   std::to_string(passes));
            nextInvitationAt = t + kFirstInvitationS;
        }
    } else if (!servingCustomer) {
        servingCustomer = true;
    }
    if (!r.say.empty()) {
        say(r.say, t, r.personal);
    }
    prefetchAfter(reply, t);
}

void Kiosk::Impl::customer(dialogue::Event::Kind kind, const std::string& value, double t) {
    apply(engine.handle({kind, value}, t), t);
}

void Kiosk::Impl::onEvent(const ui::InputEvent& e, double t) {
    const bool busy = speakingNow() || pending.has_value();
    const bool mayAct = !busy || reply.bargeIn;
    const bool typing = reply.input && reply.choices.empty();
    // the attendant's own controls work at any time
    const auto repeat = [&] { customer(dialogue::Event::Kind::Repeat, "", t); };
    const auto toggleLipReading = [&] {
        lipReading = !lipReading;
        prefetchAfter(reply, t);  // the next sentences in the new pace
    };
    const auto choose = [&](size_t i) {
        if (i < reply.choices.size() && mayAct) {
            customer(dialogue::Event::Kind::Key, reply.choices[i].key, t);
        }
    };
    if (e.kind == ui::InputEvent::Kind::Quit) {
        running = false;
        return;
    }
    if (e.kind == ui::InputEvent::Kind::Touch) {
        const auto hit = [&](const ui::Rect& r) {
            return e.x >= r.x && e.x < r.right() && e.y >= r.y && e.y < r.bottom();
        };
        for (size_t i = 0; i < layout.options.size() && i < reply.choices.size(); ++i) {
            if (hit(layout.options[i].rect)) {
                choose(i);
                return;
            }
        }
        if (hit(layout.repeat)) {
            repeat();
        } else if (hit(layout.volumeDown)) {
            setVolume(volume - 1);
        } else if (hit(layout.volumeUp)) {
            setVolume(volume + 1);
        } else if (hit(layout.lipReadingToggle)) {
            toggleLipReading();
        } else if (engine.onWelcomeScreen()) {
            customer(dialogue::Event::Kind::Arrive, "", t);
        } else if (speakingNow() && reply.bargeIn) {
            customer(dialogue::Event::Kind::BargeIn, "", t);
        }
        return;
    }
    const std::string& key = e.key;
    if (key == "Repeat") {
        repeat();
    } else if (key == "VolumeUp") {
        setVolume(volume + 1);
    } else if (key == "VolumeDown") {
        setVolume(volume - 1);
    } else if (key == "LipReading") {
        toggleLipReading();
    } else if (key == "Escape") {
        customer(dialogue::Event::Kind::Cancel, "", t);
    } else if (engine.onWelcomeScreen()) {
        customer(dialogue::Event::Kind::Arrive, "", t);
    } else if (!mayAct) {
        return;  // this message may not be interrupted
    } else if (key.size() == 2 && key[0] == 'F') {
        choose(static_cast<size_t>(key[1] - '1'));
    } else if (key == "Enter") {
        if (typing && !typed.empty()) {
            customer(dialogue::Event::Kind::Input, dialogue::fromSecret(typed), t);
        }
    } else if (key == "Backspace") {
        if (!typed.empty()) {
            typed.pop_back();
        }
    } else if (typing) {
        stopSpeech();  // typing while the question is read: the customer knows it
        if (typed.size() < kMaxTyped) {
            typed.append(key.data(), key.size());
            const int length = reply.input->length;
            if (length == 0 || typed.size() >= static_cast<size_t>(length)) {
                prefetchAfter(reply, t);
            }
        }
    } else {
        customer(dialogue::Event::Kind::Key, key, t);
    }
}

// The demo customer acts through the same input path as a real one (SDL's event queue).
void Kiosk::Impl::demo(double t) {
    if (!o.demo || speakingNow() || pending) {
        return;
    }
    const DemoAction a = demoCustomer.next(reply, engine, t);
    switch (a.kind) {
        case DemoAction::Kind::Wait:
            break;
        case DemoAction::Kind::Touch:
            display.simulateTouch(0.5, 0.3);
            break;
        case DemoAction::Kind::Keys:
            for (const auto& key : a.keys) {
                display.simulateKey(key);
            }
            break;
        case DemoAction::Kind::Input:  // letters: the touch keyboard
            customer(dialogue::Event::Kind::Input, a.text, t);
            break;
    }
}

void Kiosk::Impl::attract(double t) {
    if (!engine.onWelcomeScreen() || speakingNow() || pending || t < nextInvitationAt) {
        return;
    }
    say(kInvitation, t);
    nextInvitationAt =
        t + kInvitationEveryS * std::uniform_real_distribution<double>(0.8, 1.2)(random);
}

void Kiosk::Impl::startReadySpeech() {
    if (!pending) {
        return;
    }
    if (worker.failed(pending->text, pending->slow)) {
        pending.reset();  // captions only; the worker warned
        return;
    }
    auto u = worker.ready(pending->text, pending->slow);
    if (!u) {
        return;
    }
    speaking = std::move(u);
    track = synth::buildVisemeTrack(speaking->phones, *in.tables);
    player->play(*speaking);
    heardAll = false;
    promptHeardReported = false;
    decidedAt = pending->decidedAt;
    awaitingFirstFrame = true;
    avSumMs = avWorstMs = firstFrameMs = 0;
    avFrames = 0;
    utteranceNode = screenName();
    said = pending->text;
    saidPersonal = pending->personal;
    ++utterances;
    pending.reset();
}

// "utterance 12 at node pedir_senha: 2310 ms of audio, first frame 35 ms after the decision,
// A/V mean 6.1 ms, worst 14.0 ms over 57 frames"
void Kiosk::Impl::recordUtteranceHeard() {
    if (!in.log || !speaking) {
        return;
    }
    char line[256];
    std::snprintf(line, sizeof line,
                  "utterance %d at node %s: %.0f ms of audio, first frame %.0f ms after the "
                  "decision, A/V mean %.1f ms, worst %.1f ms over %zu frames%s",
                  utterances, utteranceNode.c_str(), speaking->audioMs(), firstFrameMs,
                  avFrames > 0 ? avSumMs / static_cast<double>(avFrames) : 0.0, avWorstMs,
                  static_cast<size_t>(avFrames),
                  player->usingWallClock() ? " (wall clock: no audio device)" : "");
    record(line);
}

// The mouth on the audio clock while speaking, at rest otherwise; blinks and breath always.
void Kiosk::Impl::updateFace(double t) {
    poseMs.reset();
    if (speaking && !heardAll) {
        if (player->finished()) {
            heardAll = true;
            if (player->usingWallClock()) {
                ++stats.wallClockUtterances;
            }
            recordUtteranceHeard();
        } else {
            // the frame shows what will be heard when it reaches the screen, one drawing later
            poseMs = std::min(player->heardMs() + leadMs, speaking->audioMs());
            renderer.renderMouth(synth::poseAt(track, *base, *poseMs), mouth);
            ++mouthVersion;
        }
    }
    frame.face = &base->face;
    frame.faceVersion = 1;
    // without a pose, the base face's own mouth is the rest pose
    frame.mouth =
        poseMs ? ui::FaceLayer{&mouth, mouthVersion, base->cropX, base->cropY} : ui::FaceLayer{};
    const bool blink = idle.eyesClosed(t) && !base->eyesClosed.pixels.empty();
    frame.eyes =
        blink ? ui::FaceLayer{&base->eyesClosed, 1, base->eyesX, base->eyesY} : ui::FaceLayer{};
    frame.faceZoom = IdleLife::breathZoom(t);
}

void Kiosk::Impl::compose() {
    ui::LayoutRequest request;
    request.screen = screen;
    request.faceWidth = base->face.width;
    request.faceHeight = base->face.height;
    request.options = static_cast<int>(std::min<size_t>(reply.choices.size(), 8));
    request.entryField = reply.input && reply.choices.empty();
    request.lipReading = lipReading;
    layout = ui::layOut(request);
    frame.faceSource = layout.faceSource;
    frame.faceRect = layout.face;
    frame.caption = reply.caption;
    frame.highlightOffset = frame.highlightLength = 0;
    const bool captionSpoken = speaking && reply.caption == speaking->text;
    if (poseMs && captionSpoken) {
        for (const auto& w : speaking->words) {
            if (w.startMs <= *poseMs) {
                frame.highlightOffset = w.textOffset;
                frame.highlightLength = w.textLength;
            }
        }
        frame.captionFocus = frame.highlightOffset;
    } else {
        // said to its end: its last lines stay in view, to be read again
        frame.captionFocus = captionSpoken && heardAll ? reply.caption.size() : 0;
    }
    frame.captionRect = layout.captions;
    frame.captionFontPx = layout.captionFontPx;
    frame.textFontPx = layout.textFontPx;
    frame.buttons.clear();
    for (size_t i = 0; i < layout.options.size(); ++i) {
        frame.buttons.push_back(
            {layout.options[i].rect, reply.choices[i].label, layout.options[i].sideKey});
    }
    frame.buttons.push_back({layout.repeat, "Repetir", ""});
    frame.buttons.push_back({layout.volumeDown, "Volume −", ""});
    frame.buttons.push_back({layout.volumeUp, "Volume +", ""});
    frame.buttons.push_back(
        {layout.lipReadingToggle, lipReading ? "Leitura labial: ligada" : "Leitura labial", ""});
    frame.entry.reset();
    if (request.entryField) {
        std::string shown;
        for (const char c : typed) {
            shown += reply.input->secret ? std::string("•") : std::string(1, c);
        }
        frame.entry = shown;
        frame.entryRect = layout.entry;
    }
}

// One picture of each screen of the session, taken mid-sentence (the mouth open, a word lit).
void Kiosk::Impl::screenshotOfScreen() {
    if (o.screenshotDir.empty() || !poseMs || !speaking) {
        return;
    }
    const std::string name = screenName();
    if (name == screenshotOfNode || *poseMs < speaking->audioMs() / 2) {
        return;
    }
    screenshotOfNode = name;
    char file[64];
    std::snprintf(file, sizeof file, "%02d-", ++screenshots);
    display.saveScreenshot(o.screenshotDir / (file + name + ".png"));
}

Kiosk::Kiosk(const KioskInputs& inputs, const KioskOptions& options)
    : impl_(std::make_unique<Impl>(inputs, options)) {}

Kiosk::~Kiosk() = default;

bool Kiosk::step() {
    Impl& k = *impl_;
    const double t = k.now();
    for (const auto& e : k.display.poll()) {
        k.onEvent(e, t);
    }
    // time passes for the customer only once the attendant has finished speaking
    if (k.speaking && k.heardAll && !k.promptHeardReported) {
        k.engine.promptHeard(k.decidedAt, t);
        k.promptHeardReported = true;
    }
    if (!k.speakingNow() && !k.pending) {
        if (const auto r = k.engine.tick(t)) {
            const std::string from = k.screenName();
            k.apply(*r, t);
            k.record("no answer at node " + from +
                     (k.engine.onWelcomeScreen() ? ": back to the start" : ": asked again"));
        }
    }
    // after the goodbye, the welcome screen again
    if (k.engine.onWelcomeScreen() && k.reply.screen != dialogue::Reply::Screen::Welcome &&
        !k.speakingNow() && !k.pending && t >= k.replyAt + kGoodbyeStaysS) {
        dialogue::Reply welcome;
        welcome.caption = kInvitation;
        k.apply(welcome, t);
        k.forgetCustomer();  // the goodbye that said values back has been heard
    }
    k.attract(t);
    k.demo(t);
    k.startReadySpeech();
    k.updateFace(t);
    k.compose();
    k.display.show(k.frame);
    if (k.in.heartbeat) {
        k.in.heartbeat();
    }
    const double shown = k.now();
    if (k.poseMs) {
        // the frame is on the screen now: how far the sound has moved past what it shows
        const double heard = k.player->heardMs();
        if (heard < k.speaking->audioMs()) {
            const double av = std::abs(heard - *k.poseMs);
            k.avSumMs += av;
            k.avWorstMs = std::max(k.avWorstMs, av);
            ++k.avFrames;
            if (k.o.stats) {  // every frame's figure only when asked: a kiosk runs for months
                k.stats.avMs.push_back(av);
            }
            k.leadMs = std::clamp(0.9 * k.leadMs + 0.1 * (heard - (*k.poseMs - k.leadMs)), 0.0,
                                  2 * kFramePeriodS * 1000);
        }
        if (k.awaitingFirstFrame && *k.poseMs > 0) {
            k.firstFrameMs = (shown - k.decidedAt) * 1000;
            if (k.o.stats) {
                k.stats.firstFrameMs.push_back(k.firstFrameMs);
            }
            k.awaitingFirstFrame = false;
        }
    }
    if (k.recording) {
        k.recording->advance(shown, k.heardAll ? nullptr : k.speaking.get(), k.utterances, k.poseMs,
                             [&k](std::vector<uint8_t>& rgba) { k.display.capture(rgba); });
    }
    k.screenshotOfScreen();
    if (k.o.pace) {
        const double done = k.now();
        if (done - k.previousFrame < kFramePeriodS) {
            std::this_thread::sleep_for(
                std::chrono::duration<double>(kFramePeriodS - (done - k.previousFrame)));
        }
    }
    const double end = k.now();
    if (k.previousFrame > 0 || end > 0) {
        if (k.o.stats) {
            k.stats.frameMs.push_back((end - k.previousFrame) * 1000);
        }
        if (end - k.previousFrame > 1.5 * kFramePeriodS) {
            ++k.stats.late;
        }
    }
    k.previousFrame = end;
    if (k.o.runForS > 0 && end >= k.o.runForS) {
        k.running = false;
    }
    if (k.o.passes > 0 && k.passes >= k.o.passes && !k.speakingNow() && !k.pending) {
        k.running = false;
    }
    if (k.running && k.in.stopRequested && k.in.stopRequested()) {
        k.record("stop requested: ending the session");
        k.running = false;
    }
    return k.running;
}

void Kiosk::finish(std::ostream& out) {
    Impl& k = *impl_;
    k.stopSpeech();
    // The fade-out is heard before the stream closes (closing aborts what is queued): a SIGTERM
    // ends the speech without a click. Bounded, as a device that stopped never finishes.
    for (int i = 0; i < 100 && k.speaking && !k.player->finished(); ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (!k.o.screenshot.empty()) {
        k.display.saveScreenshot(k.o.screenshot);
    }
    if (k.recording) {
        const video_export::ExportReport r = k.recording->finish();
        k.recording.reset();
        char line[160];
        std::snprintf(line, sizeof line, "recorded %s: %ld frames, %.1f s\n",
                      k.o.record.string().c_str(), r.frames, r.videoMs / 1000);
        out << line;
    }
    if (k.o.stats) {
        out << k.stats.line(k.utterances, k.passes);
    }
}

ui::Display& Kiosk::display() {
    return impl_->display;
}
const dialogue::Engine& Kiosk::engine() const {
    return impl_->engine;
}
const ui::Frame& Kiosk::lastFrame() const {
    return impl_->frame;
}
const ui::Layout& Kiosk::layout() const {
    return impl_->layout;
}
bool Kiosk::speaking() const {
    return impl_->speakingNow();
}
bool Kiosk::preparing() const {
    return impl_->pending.has_value();
}
const synth::Utterance* Kiosk::utterance() const {
    return impl_->speaking.get();
}
const std::string& Kiosk::said() const {
    return impl_->said;
}
int Kiosk::utterances() const {
    return impl_->utterances;
}
bool Kiosk::lipReading() const {
    return impl_->lipReading;
}
int Kiosk::volumeLevel() const {
    return impl_->volume;
}
int Kiosk::passes() const {
    return impl_->passes;
}
size_t Kiosk::personalSpeechKept() const {
    return impl_->worker.kept(true);
}

void runKiosk(const KioskInputs& inputs, const KioskOptions& options, std::ostream& out) {
    Kiosk kiosk(inputs, options);
    if (inputs.log) {
        const ui::Screen s = kiosk.display().screen();
        inputs.log("started: script " + inputs.script->file + ", screen " +
                   std::to_string(s.width) + "x" + std::to_string(s.height) +
                   (options.demo ? ", demo mode" : ""));
    }
    while (kiosk.step()) {
    }
    kiosk.finish(out);
    if (inputs.log) {
        inputs.log("stopped after " + std::to_string(kiosk.utterances()) + " utterances");
    }
}

}  // namespace rosto::kiosk
