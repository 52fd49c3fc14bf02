// The kiosk's frame loop: input, the dialogue's time, speech, the face and the screen, once a
// frame. What each does is in kiosk_input.cpp, kiosk_speech.cpp and kiosk_screen.cpp.

#include "rosto/kiosk/kiosk.hpp"

#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <stdexcept>
#include <thread>

#include "kiosk_impl.hpp"
#include "rosto/core/text.hpp"
#include "rosto/dialogue/format.hpp"

namespace rosto::kiosk {

namespace {

constexpr core::Seconds kGoodbyeStays{3};  // the last message stays after it is spoken
// a cancel's answer is logged when it comes; past this (the host's own timeout for it, with
// room), its silence is
constexpr core::Seconds kCancelAnswerWait{15};

const KioskDependencies& checked(const KioskDependencies& in) {
    if (in.display == nullptr || in.audio == nullptr || in.script == nullptr ||
        in.wording == nullptr || in.base == nullptr || in.tables == nullptr || !in.makeSpeech) {
        throw std::invalid_argument(
            "Kiosk: a display, an audio output, a script, its wording, an image base, the "
            "phonetic tables and a speech source are all needed");
    }
    return in;
}

// A drawn presenter is drawn again at the size a menu screen shows it rather than enlarged as a
// bitmap (the lip-reading mode's closer view enlarges that a little); a photograph is used as it
// is.
std::optional<synth::ImageBase> drawnToFit(const KioskDependencies& in, const ui::Screen& screen) {
    if (!in.drawBaseAt) {
        return std::nullopt;
    }
    ui::LayoutRequest request;
    request.screen = screen;
    request.faceWidth = in.base->face.width;
    request.faceHeight = in.base->face.height;
    const double scale = ui::layOut(request).faceScale;
    if (scale <= 1.05) {
        return std::nullopt;
    }
    std::optional<synth::ImageBase> drawn = in.drawBaseAt(scale);
    ::malloc_trim(0);  // the drawing's full-size canvases are gone: give their memory back
    return drawn;
}

}  // namespace

Kiosk::Impl::Impl(const KioskDependencies& inputs, const KioskOptions& options)
    : in(checked(inputs)),
      o(options),
      display(*in.display),
      player(*in.audio),
      screen(screenOf(display.screen().width, display.screen().height, options.screenInches)),
      framePeriod(core::framePeriodAt(core::usableRefreshHz(display.refreshHz()))),
      drawn(drawnToFit(inputs, screen)),
      base(drawn ? &*drawn : inputs.base),
      engine(*in.script, *in.wording,
             [hour = options.hour] { return hour >= 0 ? hour : dialogue::terminalHour(); }),
      dataHost(in.host != nullptr ? nullptr
                                  : std::make_unique<dialogue::DataHost>(*in.script, in.clock)),
      host(in.host != nullptr ? in.host : dataHost.get()),
      sync(*base, in.tables->restViseme(), player, in.clock, core::Millis(120), framePeriod),
      worker(in.makeSpeech, in.warn),
      customer(options.spokenNavigation, options.volumeLevel > 0
                                             ? std::clamp(options.volumeLevel, 1, kVolumeLevels)
                                             : kDefaultVolumeLevel),
      nextInvitationAt(kFirstInvitation),
      demoCustomer(*in.script) {
    start = in.clock();
    headFrame = synth::headFrameOf(*base);
    if (o.headMotion) {
        eyeMap = synth::EyeMap::of(*base);
    }
    if (!o.headLog.empty()) {
        headLog = std::make_unique<std::ofstream>(o.headLog);
        if (!*headLog) {
            throw std::runtime_error("cannot write the head log " + o.headLog.string());
        }
        *headLog << "# t_s\tutterance\tms\trotation_deg\tdx\tdy\tscale\tgaze_x\tgaze_y (shifts "
                    "in face heights, the gaze in eye widths); phrase_ends\tutterance\tms,...\n";
    }
    reply.caption = in.wording->invitation;
    expression.target(expressionOf(dialogue::moodOf(*in.script, reply)), 0);
    setVolume(customer.volume);
    if (!o.record.empty()) {
        recording = std::make_unique<SessionRecording>(o.record, screen.width, screen.height,
                                                       in.sampleRate);
    }
    if (!o.screenshotDir.empty()) {
        std::filesystem::create_directories(o.screenshotDir);
    }
    warnAboutMissingGlyphs();
    // the first customer's greeting is ready before anyone touches the screen
    prefetchAfter(reply, core::Seconds(0));
}

// The dialogue's own time: the customer's time to answer runs once the attendant has finished
// speaking; a timeout falls due; after the goodbye, the welcome screen again.
void Kiosk::Impl::advanceDialogue(core::Seconds t) {
    if (const auto decided = speech.takePromptHeard()) {
        engine.promptHeard(*decided, t);
    }
    collectAnswer(t);
    collectCancels(t);
    if (quiet()) {
        if (const auto r = engine.tick(t)) {
            const std::string from = screenName();
            const bool awaitingStaff = reply.screen == dialogue::Reply::Screen::Handoff;
            apply(*r, t);
            // not each "Ainda estou chamando", and a pause in typing is not an unanswered question
            if (r->said == dialogue::Reply::Said::KeepTyping) {
                log("a pause in typing at node " + from);
            } else if (engine.onWelcomeScreen() || !awaitingStaff) {
                log("no answer at node " + from +
                    (engine.onWelcomeScreen()                     ? ": back to the start"
                     : r->said == dialogue::Reply::Said::MoreTime ? ": more time offered"
                                                                  : ": asked again"));
            }
            fleet.resets += engine.onWelcomeScreen() ? 1 : 0;
        }
    }
    if (engine.onWelcomeScreen() && reply.screen != dialogue::Reply::Screen::Welcome && quiet() &&
        t >= replyAt + kGoodbyeStays) {
        dialogue::Reply welcome;
        welcome.caption = in.wording->invitation;
        apply(welcome, t);
        forgetCustomer();  // the goodbye that said values back has been heard
    }
}

// A reply that asks the host: the call starts now, while its words are said; the frame loop
// never waits for it.
void Kiosk::Impl::startCall(const dialogue::Reply& r, core::Seconds t) {
    if (calling && (r.cancelCall || r.call)) {
        calling->handle->cancel();
        // given up by the engine's time (its reply says why), or by the customer's Cancelar
        const bool byCustomer = r.callProblem.empty();
        log("call " + calling->service + " given up at node " + screenName() +
            (byCustomer ? " (the customer's Cancelar)" : " (" + r.callProblem + ")") +
            ": the host is told");
        tellHostGivenUp(
            *calling,
            byCustomer ? dialogue::CancelReason::Customer : dialogue::CancelReason::Timeout, t);
        FleetFigures::Calls& c =
            fleet.calls[{calling->service, byCustomer ? "cancelled" : "timeout"}];
        ++c.count;
        c.seconds += (t - calling->startedAt).count();
        calling.reset();
    }
    if (!r.call) {
        return;
    }
    std::set<std::string> outcomes{"ok", "error"};
    if (const dialogue::Node* n = in.script->find(r.node)) {
        for (const auto& [outcome, _] : n->on) {
            outcomes.insert(outcome);
        }
    }
    calling = Calling{*r.call, r.call->id, r.call->service,    t, host->start(*r.call),
                      {},      {},         std::move(outcomes)};
}

void Kiosk::Impl::tellHostGivenUp(const Calling& call, dialogue::CancelReason reason,
                                  core::Seconds t) {
    cancelling.push_back({call.service, host->cancel(call.request, reason), t});
}

// What the host answers to a cancel, for the journal: `cancelled`, or `too_late` when it had
// acted already (then a person must look at what was done).
void Kiosk::Impl::collectCancels(core::Seconds t) {
    for (auto it = cancelling.begin(); it != cancelling.end();) {
        std::optional<dialogue::HostAnswer> a = it->handle->poll();
        if (!a && t < it->since + kCancelAnswerWait) {
            ++it;
            continue;
        }
        log(a ? "the host answered the cancel of " + it->service + ": " + a->outcome +
                    (a->problem.empty() ? "" : " (" + a->problem + ")")
              : "the host did not answer the cancel of " + it->service + " in time");
        it = cancelling.erase(it);
    }
}

// The host's answer, taken once the attendant has finished speaking (the words said while the
// host was asked are not cut off).
void Kiosk::Impl::collectAnswer(core::Seconds t) {
    if (!calling) {
        return;
    }
    if (!calling->answer) {
        calling->answer = calling->handle->poll();
        calling->answeredAt = t;
    }
    if (!calling->answer || !quiet()) {
        return;
    }
    const Calling done = std::move(*calling);
    calling.reset();
    if (done.answer->outcome == dialogue::kOutcomeTimeout) {
        // the host's own deadline came first: it is told the call is given up all the same
        tellHostGivenUp(done, dialogue::CancelReason::Timeout, t);
    }
    const std::optional<dialogue::HostAnswer>& answer = done.answer;
    char ms[32];
    std::snprintf(ms, sizeof ms, "%.0f ms", (done.answeredAt - done.startedAt).count() * 1000);
    log("call " + done.service + ": " + answer->outcome + " in " + ms +
        (answer->problem.empty() ? "" : " (" + answer->problem + ")"));
    // what a host invents beyond the script's ways is one series, not one more for each word
    FleetFigures::Calls& figures = fleet.calls[{
        done.service, done.outcomes.count(answer->outcome) ? answer->outcome : "other"}];
    ++figures.count;
    figures.seconds += (done.answeredAt - done.startedAt).count();
    if (const auto r = engine.answered(done.id, *answer, t)) {
        apply(*r, t);
    }
}

void Kiosk::Impl::present() {
    compose(now());
    display.show(frame);
    if (in.heartbeat) {
        in.heartbeat();
    }
    measureShown(now());
}

// The frame is on the screen now: how far the sound has moved past what it shows, and how long
// the first frame of a reply took from the decision.
void Kiosk::Impl::measureShown(core::Seconds shown) {
    if (!pose) {
        return;
    }
    if (const auto lag = sync.shown()) {
        fleet.avWorstMs = std::max(fleet.avWorstMs, std::abs(lag->count()));
        if (o.stats) {
            stats.avMs.push_back(std::abs(lag->count()));  // every frame's only when asked
        }
    }
    if (const auto first = speech.takeFirstFrame(shown); first && o.stats) {
        stats.firstFrameMs.push_back(first->count());
    }
    if (recording) {
        recording->advance(shown.count(), speech.heardAll() ? nullptr : speech.utterance(),
                           speech.count(),
                           pose ? std::optional<double>(pose->count()) : std::nullopt,
                           [this](std::vector<uint8_t>& rgba) { display.capture(rgba); });
    }
}

// Waits out the rest of the frame (where asked) and counts the frame's time.
void Kiosk::Impl::paceAndTime() {
    if (o.pace) {
        const core::Seconds done = now();
        if (done - previousFrame < framePeriod) {
            std::this_thread::sleep_for(framePeriod - (done - previousFrame));
        }
    }
    const core::Seconds end = now();
    if (previousFrame.count() > 0 || end.count() > 0) {
        if (o.stats) {
            stats.frameMs.push_back(core::Millis(end - previousFrame).count());
        }
        if (end - previousFrame > 1.5 * framePeriod) {
            ++stats.late;
        }
    }
    previousFrame = end;
}

// Once a minute (and at the end), for node_exporter: a failure is logged, the kiosk serves on.
void Kiosk::Impl::writeFleetFigures(core::Seconds t, bool now) {
    if (o.metricsFile.empty() || (!now && t < nextFiguresAt)) {
        return;
    }
    nextFiguresAt = t + core::Seconds(60);
    fleet.utterances = speech.count();
    fleet.sessions = passes;
    fleet.lateFrames = stats.late;
    fleet.wallClockUtterances = stats.wallClockUtterances;
    if (!writeAtomically(o.metricsFile, fleet.text())) {
        log("the fleet figures could not be written to " + o.metricsFile.string());
    }
}

bool Kiosk::Impl::keepsRunning() {
    if (o.runFor.count() > 0 && previousFrame >= o.runFor) {
        running = false;
    }
    if (o.passes > 0 && passes >= o.passes && quiet()) {
        running = false;
    }
    if (running && in.stopRequested && in.stopRequested()) {
        log("stop requested: ending the session");
        running = false;
    }
    return running;
}

Kiosk::Kiosk(const KioskDependencies& inputs, const KioskOptions& options)
    : impl_(std::make_unique<Impl>(inputs, options)) {}

Kiosk::~Kiosk() = default;

bool Kiosk::step() {
    Impl& k = *impl_;
    const core::Seconds t = k.now();
    for (const auto& e : k.display.poll()) {
        k.onEvent(e, t);
    }
    k.engine.sayWholeLists(k.customer.spokenNavigation);
    k.advanceDialogue(t);
    k.attract(t);
    k.demo(t);
    k.startReadySpeech();
    k.updateFace(t);
    k.present();
    k.screenshotOfScreen();
    k.paceAndTime();
    k.writeFleetFigures(t, false);
    return k.keepsRunning();
}

void Kiosk::finish(std::ostream& out) {
    Impl& k = *impl_;
    k.writeFleetFigures(k.now(), true);
    k.stopSpeech();
    // The fade-out is heard before the stream closes (closing aborts what is queued): a SIGTERM
    // ends the speech without a click. Bounded, as a device that stopped never finishes.
    for (int i = 0; i < 100 && k.speech.speakingNow(); ++i) {
        k.sync.mediaTime();  // asks the device whether the fade has been heard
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
        out << k.stats.line(k.speech.count(), k.passes);
    }
}

ui::Display& Kiosk::display() {
    return impl_->display;
}
const dialogue::Engine& Kiosk::engine() const {
    return impl_->engine;
}
const dialogue::Reply& Kiosk::shownReply() const {
    return impl_->reply;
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
    return impl_->speech.utterance();
}
const std::string& Kiosk::said() const {
    return impl_->speech.said();
}
int Kiosk::utterances() const {
    return impl_->speech.count();
}

synth::Expression expressionOf(dialogue::Mood mood) {
    switch (mood) {
        case dialogue::Mood::Smile:
            return {1, 0, 0};
        case dialogue::Mood::Attentive:
            return {0, 1, 0};
        case dialogue::Mood::Concern:
            return {0, 0, 1};
        case dialogue::Mood::Neutral:
            break;
    }
    return {};
}

synth::Expression Kiosk::expression() const {
    return impl_->shownExpression;
}

synth::HeadPose Kiosk::headPose() const {
    return impl_->headPose;
}

synth::Gaze Kiosk::gaze() const {
    return impl_->shownGaze;
}

bool Kiosk::lipReading() const {
    return impl_->customer.lipReading;
}
int Kiosk::volumeLevel() const {
    return impl_->customer.volume;
}
int Kiosk::passes() const {
    return impl_->passes;
}
core::Seconds Kiosk::framePeriod() const {
    return impl_->framePeriod;
}
size_t Kiosk::personalSpeechKept() const {
    return impl_->worker.kept(true);
}

void runKiosk(const KioskDependencies& inputs, const KioskOptions& options, std::ostream& out) {
    Kiosk kiosk(inputs, options);
    if (inputs.log) {
        const ui::Screen s = kiosk.display().screen();
        inputs.log("started: script " + inputs.script->file + ", screen " +
                   std::to_string(s.width) + "x" + std::to_string(s.height) + " at " +
                   core::text::formatMs(1 / kiosk.framePeriod().count()) + " Hz" +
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
