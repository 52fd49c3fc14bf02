// Spoken navigation, for a customer who cannot see the screen (ADA 2010 §707.5, ABNT NBR 15250):
// everything the screen shows is also said — the prompt, each option with its key, what an
// entry expects, each key typed (a tone for a secret) — Repetir says the whole screen again, a
// help key explains the keys, and a privacy curtain blanks the screen while the voice goes on,
// as Brazilian bank terminals do when headphones are plugged in.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "entry.hpp"
#include "kiosk_impl.hpp"

namespace rosto::kiosk {

namespace {

constexpr double kToneMs = 90;
constexpr double kToneHz = 880;
constexpr double kClickMs = 12;
constexpr double kClickHz = 2000;

// A short tone, faded in and out so it does not click, with a silent phone for the mouth.
std::shared_ptr<const synth::Utterance> tone(int sampleRate, double ms, double hz) {
    auto u = std::make_shared<synth::Utterance>();
    u->sampleRate = sampleRate;
    const size_t n = static_cast<size_t>(sampleRate * ms / 1000);
    u->samples.resize(n);
    const double length = static_cast<double>(n);
    for (size_t i = 0; i < n; ++i) {
        const double at = static_cast<double>(i);
        const double edge = std::min({1.0, at / (0.2 * length), (length - at) / (0.2 * length)});
        u->samples[i] = static_cast<int16_t>(6000 * edge *
                                             std::sin(2 * std::numbers::pi * hz * at / sampleRate));
    }
    u->phones.phones.push_back({"#", 0, 1000.0 * static_cast<double>(n) / sampleRate, 0});
    return u;
}

}  // namespace

// `next` after the sentence `text`, with the stop `text` may lack ("Toque na tela para começar"
// is a caption of its own, without one).
std::string Kiosk::Impl::sentenceAfter(const std::string& text, const std::string& next) {
    if (text.empty() || next.empty()) {
        return text + next;
    }
    const char last = text.back();
    const bool stopped = last == '.' || last == '?' || last == '!' || last == ':';
    return text + (stopped ? " " : ". ") + next;
}

// What spoken navigation adds to a reply's words: the options with their keys, what an entry
// expects, the way out of a hand-off. Said and shown alike (the caption, when the screen is on).
std::string Kiosk::Impl::screenSpoken(const dialogue::Reply& r) const {
    const dialogue::Wording& w = *in.wording;
    std::string out;
    const auto add = [&out](const std::string& s) {
        if (!s.empty()) {
            out += (out.empty() ? "" : " ") + s;
        }
    };
    if (r.screen == dialogue::Reply::Screen::Welcome) {
        add(w.spokenWelcome);
    } else if (r.screen == dialogue::Reply::Screen::Handoff) {
        add(w.handoffStatus);
        add(w.spokenHandoff);
    } else if (typingAnswer(r)) {
        add(dialogue::Wording::filledIn(w.spokenEntry,
                                        {{"esperado", dialogue::expectationOf(*r.input, w)}}));
    } else if (!r.choices.empty() && r.choices.front().label == r.choices.front().key) {
        // numbers to choose from: "Tecle 1, 2 ou 3."
        std::string keys;
        for (size_t i = 0; i < r.choices.size(); ++i) {
            keys += (i == 0                      ? ""
                     : i + 1 == r.choices.size() ? " " + w.orWord + " "
                                                 : ", ") +
                    r.choices[i].key;
        }
        add(dialogue::Wording::filledIn(w.spokenNumbers, {{"teclas", keys}}));
    } else {
        for (const auto& c : r.choices) {
            if (c.available) {  // a greyed option is not offered
                add(dialogue::Wording::filledIn(w.spokenOption,
                                                {{"opcao", c.label}, {"tecla", c.key}}));
            }
        }
    }
    return out;
}

dialogue::Reply Kiosk::Impl::spokenAsShown(dialogue::Reply r) const {
    if (!customer.spokenNavigation) {
        return r;
    }
    const std::string extra = screenSpoken(r);
    if (r.screen == dialogue::Reply::Screen::Welcome) {
        // keys, not "Toque na tela" (a goodbye is said first); the caption stays the sighted's
        // one line
        r.say = r.say == in.wording->invitation ? extra : sentenceAfter(r.say, extra);
        r.pieces.clear();
        return r;
    }
    if (r.screen == dialogue::Reply::Screen::Menu && r.said == dialogue::Reply::Said::Again &&
        !r.personal) {
        // the script's words for a menu not answered may point at the screen ("toque em…"):
        // its options again instead, which is what a customer who cannot see needs (a read-back
        // asked again keeps its value)
        r.say = r.caption = sentenceAfter(in.wording->spokenChoose, extra);
        r.pieces.clear();
        return r;
    }
    r.say = sentenceAfter(r.say, extra);
    r.caption = sentenceAfter(r.caption, extra);
    return r;
}

// One key a numeric keypad has, in turn: the voice on behind the curtain (private by default,
// as with headphones plugged in), the screen lit, the voice off.
void Kiosk::Impl::toggleSpokenNavigation(core::Seconds t) {
    const dialogue::Wording& w = *in.wording;
    if (customer.spokenNavigation && customer.curtain) {
        customer.curtain = false;
        return say(w.spokenLit, t);
    }
    customer.spokenNavigation = !customer.spokenNavigation;
    customer.curtain = customer.spokenNavigation;
    log(std::string("spoken navigation ") + (customer.spokenNavigation ? "on" : "off"));
    if (!customer.spokenNavigation) {
        return say(w.spokenOff, t);
    }
    const dialogue::Reply shown = spokenAsShown(reply);
    reply.caption = shown.caption;
    say(w.spokenOn + " " + shown.say, t, reply.personal);
}

void Kiosk::Impl::toggleCurtain(core::Seconds t) {
    customer.curtain = !customer.curtain;
    say(customer.curtain ? in.wording->curtainOn : in.wording->curtainOff, t);
}

void Kiosk::Impl::sayHelp(core::Seconds t) {
    say(in.wording->spokenHelp, t);
}

// A key typed, heard: its character, or a tone for a secret; a click on a touched key where the
// operator wants one.
void Kiosk::Impl::echoTyped(char c, bool touched) {
    if (customer.spokenNavigation && !reply.input->secret) {
        return say(std::string(1, c), now());
    }
    if (customer.spokenNavigation) {
        static thread_local std::shared_ptr<const synth::Utterance> secretTone;
        if (!secretTone || secretTone->sampleRate != in.sampleRate) {
            secretTone = tone(in.sampleRate, kToneMs, kToneHz);
        }
        return play(secretTone, now(), false, "");
    }
    if (touched && o.keyClick) {
        static thread_local std::shared_ptr<const synth::Utterance> click;
        if (!click || click->sampleRate != in.sampleRate) {
            click = tone(in.sampleRate, kClickMs, kClickHz);
        }
        play(click, now(), false, "");
    }
}

}  // namespace rosto::kiosk
