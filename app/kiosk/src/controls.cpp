#include "controls.hpp"

#include "entry.hpp"

namespace rosto::kiosk {

namespace {

// Voltar beside a menu's options wherever Cancelar is, room left for both.
bool showsBack(const dialogue::Reply& reply) {
    return reply.wayBack && reply.choices.size() + 2 <= dialogue::kMaxOptions;
}

void addOptions(const ui::Layout& layout, const dialogue::Reply& reply,
                const dialogue::Wording& wording, std::vector<Control>& out) {
    if (reply.screen == dialogue::Reply::Screen::Handoff) {
        if (!layout.options.empty()) {
            Control c;
            c.does = Control::Does::BackToStart;
            c.view = {layout.options.front(), wording.backToStart, "", ui::ButtonStyle::Option};
            out.push_back(c);
        }
        return;
    }
    if (reply.screen == dialogue::Reply::Screen::Waiting) {  // the host is asked: only a way out
        if (!layout.options.empty()) {
            Control c;
            c.does = Control::Does::Cancel;
            c.view = {layout.options.front(), wording.keyCancel, "", ui::ButtonStyle::Cancel};
            c.view.enabled = reply.cancellable;  // money moving: the caption says why
            out.push_back(c);
        }
        return;
    }
    for (size_t i = 0; i < layout.options.size() && i < reply.choices.size(); ++i) {
        const dialogue::Choice& choice = reply.choices[i];
        Control c;
        c.does = Control::Does::Choose;
        c.choice = i;
        // the key the script names ("tecle 9"), on every button: a bare "2" is not yet a key
        c.view = {layout.options[i], choice.label, choice.key, ui::ButtonStyle::Option};
        c.view.enabled = choice.available;  // taken meanwhile: where it was, greyed
        out.push_back(c);
    }
    // after the options, as on a PIN pad: yellow back one step, red back to the start
    size_t at = reply.choices.size();
    if (showsBack(reply) && at < layout.options.size()) {
        Control c;
        c.does = Control::Does::Back;
        c.view = {layout.options[at++], wording.back, "", ui::ButtonStyle::Correct};
        c.view.enabled = reply.previous;
        out.push_back(c);
    }
    if (reply.wayBack && at < layout.options.size()) {
        Control c;
        c.does = Control::Does::Cancel;
        c.view = {layout.options[at], wording.keyCancel, "", ui::ButtonStyle::Cancel};
        out.push_back(c);
    }
}

void addKeys(const ui::Layout& layout, const dialogue::Reply& reply,
             const dialogue::Wording& wording, const dialogue::SecretString& typed,
             std::vector<Control>& out) {
    const dialogue::InputRequest& input = *reply.input;
    for (const ui::KeyButton& k : layout.keys) {
        Control c;
        c.view.rect = k.rect;
        switch (k.role) {
            case ui::KeyRole::Character:
                c.does = Control::Does::Type;
                c.character = k.character;
                c.view.label = std::string(1, k.character);
                c.view.style = ui::ButtonStyle::Key;
                c.view.enabled = accepts(input, k.character, typed);
                break;
            case ui::KeyRole::Correct:
                c.does = Control::Does::Correct;
                c.view.label = wording.keyCorrect;
                c.view.style = ui::ButtonStyle::Correct;
                c.view.enabled = !typed.empty();
                break;
            case ui::KeyRole::Cancel:
                c.does = Control::Does::Cancel;
                c.view.label = wording.keyCancel;
                c.view.style = ui::ButtonStyle::Cancel;
                break;
            case ui::KeyRole::Confirm:
                c.does = Control::Does::Confirm;
                c.view.label = wording.keyConfirm;
                c.view.style = ui::ButtonStyle::Confirm;
                c.view.enabled = complete(input, typed);
                break;
        }
        out.push_back(c);
    }
}

}  // namespace

const char* Control::element() const {
    switch (does) {
        case Does::Choose:
        case Does::BackToStart:
        case Does::Back:
            return "option";
        case Does::Type:
        case Does::Correct:
        case Does::Cancel:
        case Does::Confirm:
            return "key";
        case Does::Repeat:
        case Does::VolumeDown:
        case Does::VolumeUp:
        case Does::LipReading:
            break;
    }
    return "utility";
}

ui::LayoutRequest layoutRequestFor(const dialogue::Reply& reply, const ui::Screen& screen,
                                   int faceWidth, int faceHeight, bool lipReading) {
    ui::LayoutRequest request;
    request.screen = screen;
    request.faceWidth = faceWidth;
    request.faceHeight = faceHeight;
    request.panel = panelFor(reply);
    request.options =
        reply.screen == dialogue::Reply::Screen::Handoff ||
                reply.screen == dialogue::Reply::Screen::Waiting
            ? 1
            : static_cast<int>(std::min<size_t>(
                  reply.choices.size() + (reply.wayBack ? 1 : 0) + (showsBack(reply) ? 1 : 0),
                  dialogue::kMaxOptions));
    request.lipReading = lipReading;
    return request;
}

std::vector<Control> controlsFor(const ui::Layout& layout, const dialogue::Reply& reply,
                                 const dialogue::Wording& wording,
                                 const dialogue::SecretString& typed, bool lipReading) {
    std::vector<Control> out;
    if (typingAnswer(reply)) {
        addKeys(layout, reply, wording, typed, out);
    } else {
        addOptions(layout, reply, wording, out);
    }
    const std::pair<Control::Does, const ui::Rect*> utilities[] = {
        {Control::Does::Repeat, &layout.repeat},
        {Control::Does::VolumeDown, &layout.volumeDown},
        {Control::Does::VolumeUp, &layout.volumeUp},
        {Control::Does::LipReading, &layout.lipReadingToggle}};
    const std::string labels[] = {wording.repeat, wording.volumeDown, wording.volumeUp,
                                  lipReading ? wording.lipReadingOn : wording.lipReading};
    for (size_t i = 0; i < 4; ++i) {
        Control c;
        c.does = utilities[i].first;
        c.view = {*utilities[i].second, labels[i], "", ui::ButtonStyle::Utility};
        out.push_back(c);
    }
    return out;
}

std::string noticeFor(const dialogue::Reply& reply, const dialogue::Wording& wording) {
    if (reply.screen == dialogue::Reply::Screen::Handoff) {
        return wording.handoffStatus;
    }
    if (typingAnswer(reply)) {
        return dialogue::expectationOf(*reply.input, wording);
    }
    return {};
}

}  // namespace rosto::kiosk
