#pragma once

// The words the attendant itself says and shows, beside what a script says: the invitation of
// the welcome screen, the engine's fixed sentences, the read-back of what was typed, and the
// labels of the attendant's own buttons. They live in a pt-BR file in config/ (wording.conf) so
// that an operator changes them without a rebuild; every one must be there and not empty.

#include <filesystem>
#include <string>
#include <string_view>

namespace rosto::dialogue {

struct Wording {
    // the welcome screen: its caption, what Repetir says there, the attract screen's invitation
    std::string invitation;
    std::string moreTime;  // the question before a session is given up
    std::string goodbye;   // a session given up, or ended by the customer's silence
    std::string yes;       // the labels of a yes/no question's two options
    std::string no;
    // "Você digitou {valor}. Está correto?": what was typed, said back; {valor} once
    std::string readBack;
    std::string aNumber;      // a secret value, said back: "um número" …
    std::string endingIn;     // … "com final" and its last two digits, …
    std::string undisclosed;  // … or "sigiloso" when it is too short to hint at
    std::string day;          // a day of the month said back: "dia" 12
    // the attendant's buttons
    std::string repeat;
    std::string volumeDown;
    std::string volumeUp;
    std::string lipReading;
    std::string lipReadingOn;

    // "Você digitou 1 2 3. Está correto?" for `value`.
    std::string readBackOf(const std::string& value) const;
};

// "KEY text" lines, ';' comment lines, UTF-8. InputError naming the file and the line for an
// unknown or repeated key, an empty text or a read-back without {valor}; naming the file for a
// key that is missing.
Wording parseWording(std::string_view content, const std::string& file);
Wording loadWording(const std::filesystem::path& file);

}  // namespace rosto::dialogue
