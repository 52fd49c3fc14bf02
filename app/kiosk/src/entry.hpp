#pragma once

// What the panel shows for a reply, and the entry being typed as the customer sees it: the
// places still to come (six for a six-digit account, the CPF's 000.000.000-00), a secret's
// characters as dots, and which characters the question can still take.

#include <string>

#include "rosto/dialogue/engine.hpp"
#include "rosto/dialogue/secret.hpp"
#include "rosto/ui/layout.hpp"

namespace rosto::kiosk {

// The customer types the answer (a question without buttons to choose from).
bool typingAnswer(const dialogue::Reply& reply);
// The keyboard for codes, the keypad for other typed answers, buttons otherwise.
ui::Panel panelFor(const dialogue::Reply& reply);

// The most characters the answer takes.
size_t capacityOf(const dialogue::InputRequest& input);
// Whether `c` may be typed after `typed`: within the places, a letter only where letters are
// typed, and for a number with a range one that can still become a number in it (no 0 for an
// answer from 1 to 9).
bool accepts(const dialogue::InputRequest& input, char c, const dialogue::SecretString& typed);
// Whether `typed` is a whole answer, so that Confirmar can be pressed: every place filled, a
// number within its range, or something typed where neither is fixed.
bool complete(const dialogue::InputRequest& input, const dialogue::SecretString& typed);

struct EntryText {
    std::string typed;   // what was typed, in its mask ("529.982.2"), dots for a secret
    std::string toCome;  // the rest of the mask ("__.___-__")
};
EntryText entryText(const dialogue::InputRequest& input, const dialogue::SecretString& typed);

}  // namespace rosto::kiosk
