// What the customer does: touches, keys, and the demo customer, who acts through the same path.

#include "entry.hpp"
#include "kiosk_impl.hpp"

namespace rosto::kiosk {

namespace {
constexpr core::Seconds kPressedShows{0.15};
constexpr core::Seconds kTouchMarkShows{0.6};
// A key on the hand-off screen counts only after this: it is what a customer typing on as the
// screen changed would still press.
constexpr core::Seconds kHandoffSettles{3};
// A control is armed this long after the screen that brought it (a hand's double tap lasts less).
constexpr core::Seconds kNewControlArms{0.4};
}  // namespace

void Kiosk::Impl::customerDid(dialogue::Event::Kind kind, const std::string& value,
                              core::Seconds t) {
    apply(engine.handle({kind, value}, t), t);
}

void Kiosk::Impl::choose(size_t i, core::Seconds t) {
    const bool mayAct = quiet() || reply.bargeIn;
    if (i < reply.choices.size() && mayAct) {
        customerDid(dialogue::Event::Kind::Key, reply.choices[i].key, t);
    }
}

void Kiosk::Impl::toggleLipReading(core::Seconds t) {
    customer.lipReading = !customer.lipReading;
    prefetchAfter(reply, t);  // the next sentences in the new pace
}

void Kiosk::Impl::onEvent(const ui::InputEvent& e, core::Seconds t) {
    switch (e.kind) {
        case ui::InputEvent::Kind::Quit:
            running = false;
            break;
        case ui::InputEvent::Kind::Touch:
            onTouch(e.x, e.y, t);
            break;
        case ui::InputEvent::Kind::Key:
            onKey(e.key, t);
            break;
        case ui::InputEvent::Kind::Letter:
            onLetter(e.character, t);
            break;
    }
}

// What the screen offers where it was touched; elsewhere a touch is a customer arriving or a
// barge-in. The control shows pressed at once (the next frame), a key not available now shows
// it too but does nothing.
void Kiosk::Impl::onTouch(int x, int y, core::Seconds t) {
    engine.activity(t, !customer.typed.empty());  // any touch: the customer is there
    if (customer.curtain) {
        // the dark glass hides the buttons: nothing there may be pressed unseen, and the
        // customer hears why nothing happens and what the keys do here
        if (quiet()) {
            say(sentenceAfter(in.wording->curtainOn, screenSpoken(reply)), t);
        }
        return;
    }
    // The same hand's second tap on the screen its first one brought presses nothing there (a
    // double tap on Sim must not be a Cancelar on the next screen) and does not cut the new
    // question short, as PIN pads debounce.
    const bool secondTap = previousTouchAt && *previousTouchAt <= replyAt &&
                           replyAt - *previousTouchAt < kNewControlArms &&
                           t < replyAt + kNewControlArms;
    previousTouchAt = t;
    if (secondTap) {
        return;
    }
    pressedAt = {x, y};
    pressedUntil = t + kPressedShows;
    if (o.demo) {
        touchMarkUntil = t + kTouchMarkShows;
    }
    for (const Control& c : controls) {
        if (c.view.rect.contains(x, y)) {
            if (c.view.enabled) {
                act(c, t);
            }
            return;
        }
    }
    if (engine.onWelcomeScreen()) {
        customerDid(dialogue::Event::Kind::Arrive, "", t);
    } else if (speakingNow() && reply.bargeIn) {
        customerDid(dialogue::Event::Kind::BargeIn, "", t);
    }
}

// The attendant's own buttons work at any time; the rest only when the speech may be
// interrupted (choose and type check).
void Kiosk::Impl::act(const Control& c, core::Seconds t) {
    switch (c.does) {
        case Control::Does::Choose:
            return choose(c.choice, t);
        case Control::Does::Type:
            return type(c.character, t, true);
        case Control::Does::Correct:
            return correct(t);
        case Control::Does::Confirm:
            return confirmTyped(t);
        case Control::Does::Cancel:
            return customerDid(dialogue::Event::Kind::Cancel, "", t);
        case Control::Does::BackToStart:
            // as its key 0: a second touch on "Falar com um atendente", a second after the
            // first, must not send the customer away from the person called
            if (t >= replyAt + kHandoffSettles) {
                customerDid(dialogue::Event::Kind::Cancel, "", t);
            }
            return;
        case Control::Does::Back:
            return customerDid(dialogue::Event::Kind::Back, "", t);
        case Control::Does::Repeat:
            return customerDid(dialogue::Event::Kind::Repeat, "", t);
        case Control::Does::VolumeDown:
            return setVolume(customer.volume - 1);
        case Control::Does::VolumeUp:
            return setVolume(customer.volume + 1);
        case Control::Does::LipReading:
            return toggleLipReading(t);
    }
}

void Kiosk::Impl::type(char c, core::Seconds t, bool touched) {
    const bool mayAct = quiet() || reply.bargeIn;
    if (!mayAct || !typingAnswer(reply) || !accepts(*reply.input, c, customer.typed)) {
        return;
    }
    stopSpeech();  // typing while the question is read: the customer knows it
    customer.typed.append(&c, 1);
    engine.activity(t, true);
    echoTyped(c, touched);
    if (customer.typed.size() >= capacityOf(*reply.input)) {
        prefetchAfter(reply, t);  // Confirmar is likely next
    }
}

void Kiosk::Impl::correct(core::Seconds t) {
    if (!customer.typed.empty()) {
        customer.typed.pop_back();
    }
    engine.activity(t, !customer.typed.empty());
}

// What was typed goes to the engine, which says what is wrong with it if anything is; the
// entry is empty again either way (a refused answer is typed again from the start).
void Kiosk::Impl::confirmTyped(core::Seconds t) {
    if (typingAnswer(reply) && !customer.typed.empty()) {
        std::string value = dialogue::fromSecret(customer.typed);
        dialogue::wipe(customer.typed);
        customerDid(dialogue::Event::Kind::Input, value, t);
        dialogue::wipe(value);
    }
}

void Kiosk::Impl::onKey(ui::Key key, core::Seconds t) {
    engine.activity(t, !customer.typed.empty());  // any key: the customer is there
    const bool mayAct = quiet() || reply.bargeIn;
    switch (key) {  // the attendant's own keys work at any time
        case ui::Key::Repeat:
            return customerDid(dialogue::Event::Kind::Repeat, "", t);
        case ui::Key::VolumeUp:
            return setVolume(customer.volume + 1);
        case ui::Key::VolumeDown:
            return setVolume(customer.volume - 1);
        case ui::Key::LipReading:
            return customer.spokenNavigation ? toggleCurtain(t) : toggleLipReading(t);
        case ui::Key::SpokenNavigation:
            return toggleSpokenNavigation(t);
        case ui::Key::Help:
            return sayHelp(t);
        case ui::Key::Escape:
            return customerDid(dialogue::Event::Kind::Cancel, "", t);
        default:
            break;
    }
    if (engine.onWelcomeScreen()) {
        customerDid(dialogue::Event::Kind::Arrive, "", t);
        if (key == ui::Key::Digit0 && !customer.spokenNavigation) {
            toggleSpokenNavigation(t);  // as the invitation offers: a key every PIN pad has
        }
    } else if (!mayAct) {
        return;  // this message may not be interrupted
    } else if (const auto side = ui::sideKeyIndex(key)) {
        // the option beside the key, by position
        const int option = layout.sideKeyOption[static_cast<size_t>(*side)];
        for (const Control& c : controls) {
            if (option >= 0 && c.view.rect.x == layout.options[static_cast<size_t>(option)].x &&
                c.view.rect.y == layout.options[static_cast<size_t>(option)].y) {
                return act(c, t);
            }
        }
    } else if (key == ui::Key::Enter) {
        confirmTyped(t);
    } else if (key == ui::Key::Backspace) {
        // the yellow key: one character back in an entry, one question back on a menu
        if (typingAnswer(reply)) {
            correct(t);
        } else {
            customerDid(dialogue::Event::Kind::Back, "", t);
        }
    } else if (const auto digit = ui::digitOf(key)) {
        const char c = static_cast<char>('0' + *digit);
        if (typingAnswer(reply)) {
            type(c, t);
        } else if (reply.screen == dialogue::Reply::Screen::Handoff) {
            // zero, as the screen says, and not at once: the digits of an answer typed on as
            // the hand-off came must not take the customer away from the person coming
            if (c == '0' && t >= replyAt + kHandoffSettles) {
                customerDid(dialogue::Event::Kind::Cancel, "", t);
            }
        } else if (reply.screen == dialogue::Reply::Screen::Waiting) {
            return;  // the host is asked; Cancelar (the red key) is the way out
        } else {
            customerDid(dialogue::Event::Kind::Key, std::string(1, c), t);  // the script's key
        }
    }
}

// A letter from a keyboard: typed into a code; elsewhere R repeats and L toggles lip reading.
void Kiosk::Impl::onLetter(char letter, core::Seconds t) {
    if (typingAnswer(reply) && dialogue::rowOf(reply.input->kind).letters) {
        return type(letter, t);
    }
    if (letter == 'R') {
        onKey(ui::Key::Repeat, t);
    } else if (letter == 'L') {
        onKey(ui::Key::LipReading, t);
    }
}

// The demo customer touches what a real one would, through the same input path (SDL's event
// queue), at the middle of the control.
void Kiosk::Impl::demo(core::Seconds t) {
    if (!o.demo || !quiet()) {
        return;
    }
    const DemoAction a = demoCustomer.next(reply, engine, t);
    const auto touch = [&](const ui::Rect& r) {
        display.simulateTouchAt(r.x + r.width / 2, r.y + r.height / 2);
    };
    for (const Control& c : controls) {
        const bool wanted =
            (a.kind == DemoAction::Kind::Choose && c.does == Control::Does::Choose &&
             c.choice == a.choice) ||
            (a.kind == DemoAction::Kind::Type && c.does == Control::Does::Type &&
             c.character == a.character) ||
            (a.kind == DemoAction::Kind::Confirm && c.does == Control::Does::Confirm) ||
            (a.kind == DemoAction::Kind::BackToStart && c.does == Control::Does::BackToStart);
        if (wanted) {
            return touch(c.view.rect);
        }
    }
    if (a.kind == DemoAction::Kind::Arrive) {
        touch(layout.face);
    }
}

}  // namespace rosto::kiosk
