#include "entry.hpp"

#include <limits>
#include <optional>
#include <string_view>

#include "rosto/dialogue/format.hpp"
#include "rosto/dialogue/input_kind.hpp"

namespace rosto::kiosk {

namespace {

constexpr size_t kMostTyped = 18;  // the engine's longest number

bool hasRange(const dialogue::InputRequest& input) {
    return (input.kind == dialogue::InputKind::Digits ||
            input.kind == dialogue::InputKind::Money) &&
           (input.min || input.max);
}

constexpr size_t kMostMoneyTyped = 9;  // R$ 9.999.999,99

// The centavos typed, as a POS terminal shows them: "" → "R$ 0,00", "3" → "R$ 0,03", "3000" →
// "R$ 30,00", written by the one money format.
std::string moneyShown(const dialogue::SecretString& typed, bool secret) {
    // U+00A0: "R$" and its number never part at a line's end
    if (secret) {
        return "R$\u00a0•••";
    }
    long long centavos = 0;
    for (const char c : typed) {
        centavos = centavos * 10 + (c - '0');
    }
    std::string shown =
        dialogue::formatValue(dialogue::Format::Money, dialogue::decimalOf(centavos)).value_or("");
    return shown.rfind("R$ ", 0) == 0 ? "R$\u00a0" + shown.substr(3) : shown;
}

// Whether a number that starts with the digits `prefix`, then `next` if given (and has at most
// `capacity` digits), can lie within the input's range. Read in place: what was typed is not
// copied out of its secret memory.
bool rangeReachable(const dialogue::InputRequest& input, std::string_view prefix,
                    std::optional<char> next, size_t capacity) {
    long long value = 0;
    for (const char c : prefix) {
        value = value * 10 + (c - '0');
    }
    size_t digits = prefix.size();
    if (next) {
        value = value * 10 + (*next - '0');
        ++digits;
    }
    const long long lowest = input.min.value_or(0);
    const long long highest = input.max.value_or(std::numeric_limits<long long>::max());
    long long span = 1;  // 10^k: the numbers `prefix` followed by k more digits
    for (size_t k = 0; digits + k <= capacity; ++k) {
        const long long lo = value;
        const long long hi = value + span - 1;
        if (hi >= lowest && lo <= highest) {
            return true;
        }
        if (value > highest / 10 || span > std::numeric_limits<long long>::max() / 10) {
            break;
        }
        value *= 10;
        span *= 10;
    }
    return false;
}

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
    if (input.kind == dialogue::InputKind::Money) {
        return input.max ? std::to_string(*input.max).size() : kMostMoneyTyped;
    }
    return kMostTyped;
}

bool accepts(const dialogue::InputRequest& input, char c, const dialogue::SecretString& typed) {
    const size_t capacity = capacityOf(input);
    if (typed.size() >= capacity) {
        return false;
    }
    const bool digit = c >= '0' && c <= '9';
    const bool letter = c >= 'A' && c <= 'Z';
    if (digit && hasRange(input)) {
        return rangeReachable(input, std::string_view(typed.data(), typed.size()), c, capacity);
    }
    return digit || (letter && dialogue::rowOf(input.kind).letters);
}

bool complete(const dialogue::InputRequest& input, const dialogue::SecretString& typed) {
    if (const int places = dialogue::placesOf(input); places > 0) {
        return typed.size() == static_cast<size_t>(places);
    }
    if (typed.empty()) {
        return false;
    }
    if (hasRange(input)) {
        return rangeReachable(input, std::string_view(typed.data(), typed.size()), std::nullopt,
                              typed.size());
    }
    return true;
}

EntryText entryText(const dialogue::InputRequest& input, const dialogue::SecretString& typed) {
    const std::string mask = dialogue::maskOf(input);
    EntryText out;
    size_t next = 0;  // the next character of `typed` to place
    size_t at = 0;    // in the mask
    const auto shown = [&](char c) { return input.secret ? std::string("•") : std::string(1, c); };
    if (input.kind == dialogue::InputKind::Money) {
        out.typed = moneyShown(typed, input.secret);
        return out;
    }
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
