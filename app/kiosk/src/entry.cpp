#include "entry.hpp"

#include "rosto/dialogue/input_kind.hpp"

namespace rosto::kiosk {

namespace {

constexpr size_t kMostTyped = 18;  // the engine's longest number

}  // namespace

bool typingAnswer(const dialogue::Reply& reply) {
    return reply.input.has_value() && reply.choices.empty() &&
           reply.screen == dialogue::Reply::Screen::Input;
}

ui::Panel panelFor(const dialogue::Reply& reply) {
    if (!typingAnswer(reply)) {
        return ui::Panel::Options;
    }
    return dialogue::rowOf(reply.input->kind).letters ? ui::Panel::Keyboard : ui::Panel::Keypad;
}

size_t capacityOf(const dialogue::InputRequest& input) {
    if (const int places = dialogue::placesOf(input); places > 0) {
        return static_cast<size_t>(places);
    }
    if (input.kind == dialogue::InputKind::Digits && input.max && *input.max >= 0) {
        return std::to_string(*input.max).size();
    }
    return kMostTyped;
}

bool accepts(const dialogue::InputRequest& input, char c, size_t typed) {
    if (typed >= capacityOf(input)) {
        return false;
    }
    const bool digit = c >= '0' && c <= '9';
    const bool letter = c >= 'A' && c <= 'Z';
    return digit || (letter && dialogue::rowOf(input.kind).letters);
}

EntryText entryText(const dialogue::InputRequest& input, const dialogue::SecretString& typed) {
    const std::string mask = dialogue::maskOf(input);
    EntryText out;
    size_t next = 0;  // the next character of `typed` to place
    size_t at = 0;    // in the mask
    const auto shown = [&](char c) { return input.secret ? std::string("•") : std::string(1, c); };
    if (mask.empty()) {
        for (const char c : typed) {
            out.typed += shown(c);
        }
        return out;
    }
    for (; at < mask.size() && next < typed.size(); ++at) {
        out.typed += mask[at] == '_' ? shown(typed[next++]) : std::string(1, mask[at]);
    }
    out.toCome = mask.substr(at);
    return out;
}

}  // namespace rosto::kiosk
