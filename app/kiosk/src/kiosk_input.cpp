// What the customer does: touches, keys, and the demo customer, who acts through the same path.

#include "kiosk_impl.hpp"

namespace rosto::kiosk {

namespace {
constexpr size_t kMaxTyped = 32;
}  // namespace

void Kiosk::Impl::customer(dialogue::Event::Kind kind, const std::string& value, core::Seconds t) {
    apply(engine.handle({kind, value}, t.count()), t);
}

void Kiosk::Impl::choose(size_t i, core::Seconds t) {
    const bool mayAct = quiet() || reply.bargeIn;
    if (i < reply.choices.size() && mayAct) {
        customer(dialogue::Event::Kind::Key, reply.choices[i].key, t);
    }
}

void Kiosk::Impl::toggleLipReading(core::Seconds t) {
    lipReading = !lipReading;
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
    }
}

// The attendant's own buttons work at any time; an option only when the speech may be
// interrupted; elsewhere a touch is a customer arriving or a barge-in.
void Kiosk::Impl::onTouch(int x, int y, core::Seconds t) {
    for (size_t i = 0; i < layout.options.size() && i < reply.choices.size(); ++i) {
        if (layout.options[i].rect.contains(x, y)) {
            choose(i, t);
            return;
        }
    }
    if (layout.repeat.contains(x, y)) {
        customer(dialogue::Event::Kind::Repeat, "", t);
    } else if (layout.volumeDown.contains(x, y)) {
        setVolume(volume - 1);
    } else if (layout.volumeUp.contains(x, y)) {
        setVolume(volume + 1);
    } else if (layout.lipReadingToggle.contains(x, y)) {
        toggleLipReading(t);
    } else if (engine.onWelcomeScreen()) {
        customer(dialogue::Event::Kind::Arrive, "", t);
    } else if (speakingNow() && reply.bargeIn) {
        customer(dialogue::Event::Kind::BargeIn, "", t);
    }
}

void Kiosk::Impl::onKey(ui::Key key, core::Seconds t) {
    const bool mayAct = quiet() || reply.bargeIn;
    const bool typing = reply.input && reply.choices.empty();
    switch (key) {  // the attendant's own keys work at any time
        case ui::Key::Repeat:
            return customer(dialogue::Event::Kind::Repeat, "", t);
        case ui::Key::VolumeUp:
            return setVolume(volume + 1);
        case ui::Key::VolumeDown:
            return setVolume(volume - 1);
        case ui::Key::LipReading:
            return toggleLipReading(t);
        case ui::Key::Escape:
            return customer(dialogue::Event::Kind::Cancel, "", t);
        default:
            break;
    }
    if (engine.onWelcomeScreen()) {
        customer(dialogue::Event::Kind::Arrive, "", t);
    } else if (!mayAct) {
        return;  // this message may not be interrupted
    } else if (const auto side = ui::sideKeyIndex(key)) {
        choose(static_cast<size_t>(*side), t);
    } else if (key == ui::Key::Enter) {
        if (typing && !typed.empty()) {
            customer(dialogue::Event::Kind::Input, dialogue::fromSecret(typed), t);
        }
    } else if (key == ui::Key::Backspace) {
        if (!typed.empty()) {
            typed.pop_back();
        }
    } else if (const auto digit = ui::digitOf(key)) {
        const char c = static_cast<char>('0' + *digit);
        if (!typing) {
            customer(dialogue::Event::Kind::Key, std::string(1, c), t);
            return;
        }
        stopSpeech();  // typing while the question is read: the customer knows it
        if (typed.size() < kMaxTyped) {
            typed.append(&c, 1);
            const int length = reply.input->length;
            if (length == 0 || typed.size() >= static_cast<size_t>(length)) {
                prefetchAfter(reply, t);
            }
        }
    }
}

// The demo customer acts through the same input path as a real one (SDL's event queue).
void Kiosk::Impl::demo(core::Seconds t) {
    if (!o.demo || !quiet()) {
        return;
    }
    const DemoAction a = demoCustomer.next(reply, engine, t.count());
    switch (a.kind) {
        case DemoAction::Kind::Wait:
            break;
        case DemoAction::Kind::Touch:
            display.simulateTouch(0.5, 0.3);
            break;
        case DemoAction::Kind::Keys:
            for (const ui::Key key : a.keys) {
                display.simulateKey(key);
            }
            break;
        case DemoAction::Kind::Input:  // letters: the touch keyboard
            customer(dialogue::Event::Kind::Input, a.text, t);
            break;
    }
}

}  // namespace rosto::kiosk
