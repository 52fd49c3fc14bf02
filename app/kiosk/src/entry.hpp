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
// Whether `c` may be typed now, after `typed` characters.
bool accepts(const dialogue::InputRequest& input, char c, size_t typed);

struct EntryText {
    std::string typed;   // what was typed, in its mask ("529.982.2"), dots for a secret
    std::string toCome;  // the rest of the mask ("__.___-__")
};
EntryText entryText(const dialogue::InputRequest& input, const dialogue::SecretString& typed);

}  // namespace rosto::kiosk
