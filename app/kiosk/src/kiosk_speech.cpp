// What the attendant says and when: the engine's replies applied, speech asked of the worker
// and started on the audio clock when ready, the invitation on the attract screen.

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "kiosk_impl.hpp"
#include "rosto/dialogue/mood.hpp"
#include "rosto/synth/viseme_track.hpp"

namespace rosto::kiosk {

namespace {
// The attract screen speaks its invitation now and then, never every few seconds.
constexpr core::Seconds kInvitationEvery{150};
}  // namespace

double volumeGain(int level) {
    const int l = std::clamp(level, 1, kVolumeLevels);
    return std::pow(10.0, -3.0 * (kVolumeLevels - l) / 20);
}

void Kiosk::Impl::setVolume(int level) {
    customer.volume = std::clamp(level, 1, kVolumeLevels);
    player.setVolume(volumeGain(customer.volume));
}

// A barge-in, a new reply or typing: the sound stops and the mouth closes to rest from where it
// is, as in `rosto say --play`.
void Kiosk::Impl::stopSpeech() {
    if (speakingNow()) {
        sync.interrupt();
    }
    pending.reset();
}

void Kiosk::Impl::say(const std::string& text, core::Seconds t, bool personal) {
    stopSpeech();
    pending = Pending{text, customer.lipReading, t, personal};
    worker.request(text, customer.lipReading, personal);
}

// The end of a customer's session: nothing of them stays in the kiosk for the next one to see,
// hear or find in memory (what they typed, the speech that said their values back, the words
// on the screen are the welcome screen's).
void Kiosk::Impl::forgetCustomer() {
    dialogue::wipe(customer.typed);
    worker.forgetPersonal();
    speech.forgetPersonal();
    if (pending && pending->personal) {
        pending.reset();
    }
}

// Every way a session ends (a goodbye, the time to answer run out, Cancelar, back from a
// hand-off): the customer forgotten, the operator's settings again for the next one.
void Kiosk::Impl::endSession(core::Seconds t) {
    if (!customer.end()) {
        return;
    }
    ++passes;
    setVolume(customer.volume);
    forgetCustomer();
    log("customer session ended at node " + reply.node + "; passes " + std::to_string(passes));
    nextInvitationAt = t + kFirstInvitation;
}

// The replies the customer's next action can bring, made while this one plays: a copy of the
// engine is asked, so the guess is exactly what the engine will say (slots, alternatives).
void Kiosk::Impl::prefetchAfter(const dialogue::Reply& r, core::Seconds t) {
    std::vector<SpeechWorker::Text> texts;
    const auto ask = [&](const dialogue::Event& e) {
        dialogue::Engine probe = engine;
        const dialogue::Reply next = spokenAsShown(probe.handle(e, t));
        texts.push_back({next.say, next.personal});
    };
    if (engine.onWelcomeScreen()) {
        ask({dialogue::Event::Kind::Arrive, ""});
    }
    for (const auto& c : r.choices) {
        ask({dialogue::Event::Kind::Key, c.key});
    }
    if (reply.input && reply.choices.empty() && !customer.typed.empty()) {
        ask({dialogue::Event::Kind::Input,
             dialogue::fromSecret(customer.typed)});  // should Enter come now
    }
    if (const auto due = engine.nextDeadline()) {
        dialogue::Engine probe = engine;
        if (const auto later = probe.tick(*due)) {
            const dialogue::Reply next = spokenAsShown(*later);
            texts.push_back({next.say, next.personal});
        }
    }
    worker.prefetch(texts, customer.lipReading);
}

void Kiosk::Impl::apply(const dialogue::Reply& engineReply, core::Seconds t) {
    const dialogue::Reply r = spokenAsShown(engineReply);
    if (r.stopSpeech) {
        stopSpeech();
    }
    if (r.node != reply.node || r.screen != reply.screen) {
        dialogue::wipe(customer.typed);
        expression.target(expressionOf(dialogue::moodOf(*in.script, r)), t.count());
        glanceDue = !r.choices.empty() || r.input.has_value();
    }
    if (r.slotsCleared) {
        forgetCustomer();
    }
    startCall(r, t);
    if (r.screen == dialogue::Reply::Screen::Handoff && reply.screen != r.screen) {
        ++fleet.handoffs;
    }
    if (!r.callProblem.empty()) {
        log("call at node " + r.node + " went its error way: " + r.callProblem);
    }
    reply = r;
    replyAt = t;
    if (r.screen == dialogue::Reply::Screen::Welcome && r.caption.empty()) {
        reply.caption = in.wording->invitation;
    }
    if (engine.onWelcomeScreen()) {
        endSession(t);
    } else {
        customer.begin();
    }
    if (!r.say.empty()) {
        say(r.say, t, r.personal);
    }
    prefetchAfter(reply, t);
}

void Kiosk::Impl::attract(core::Seconds t) {
    if (!engine.onWelcomeScreen() || !quiet() || t < nextInvitationAt) {
        return;
    }
    // said, not shown: the customer who needs it cannot read the screen
    say(customer.spokenNavigation ? in.wording->spokenWelcome
                                  : sentenceAfter(in.wording->invitation, in.wording->spokenOffer),
        t);
    nextInvitationAt =
        t + kInvitationEvery * std::uniform_real_distribution<double>(0.8, 1.2)(random);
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
    const Pending p = *pending;
    pending.reset();
    play(std::move(u), p.decidedAt, p.personal, p.text);
}

// `u` starts on the audio clock now; `text` is what it says (empty for a tone).
void Kiosk::Impl::play(std::shared_ptr<const synth::Utterance> u, core::Seconds decided,
                       bool personal, const std::string& text) {
    stopSpeech();
    synth::VisemeTrack track = synth::buildVisemeTrack(u->phones, *in.tables);
    speech.start(std::move(u), std::move(track), decided, text, personal, screenName());
}

// The sound has all been heard: counted, and its record written.
void Kiosk::Impl::noteHeardAll() {
    if (!speech.takeHeardAll()) {
        return;
    }
    if (player.usingWallClock()) {
        ++stats.wallClockUtterances;
    }
    recordUtteranceHeard();
}

// "utterance 12 at node pedir_senha: 2310 ms of audio, first frame 35 ms after the decision,
// A/V mean 6.1 ms, worst 14.0 ms over 57 frames"
void Kiosk::Impl::recordUtteranceHeard() {
    if (!in.log || speech.utterance() == nullptr) {
        return;
    }
    const playback::AvStats& av = sync.stats();
    char line[256];
    std::snprintf(line, sizeof line,
                  "utterance %d at node %s: %.0f ms of audio, first frame %.0f ms after the "
                  "decision, A/V mean %.1f ms, worst %.1f ms over %d frames%s",
                  speech.count(), speech.screen().c_str(), speech.utterance()->audioMs(),
                  speech.firstFrame().count(), av.meanAbsLagMs, std::abs(av.worstLagMs), av.frames,
                  player.usingWallClock() ? " (wall clock: no audio device)" : "");
    log(line);
}

}  // namespace rosto::kiosk
