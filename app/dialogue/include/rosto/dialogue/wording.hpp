#pragma once

// The words the attendant itself says and shows, beside what a script says: the invitation of
// the welcome screen, the engine's fixed sentences, the read-back of what was typed, and the
// labels of the attendant's own buttons. They live in a pt-BR file in config/ (wording.conf) so
// that an operator changes them without a rebuild; every one must be there and not empty.

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rosto/core/log.hpp"

namespace rosto::dialogue {

struct Wording {
    // the welcome screen: its caption, what Repetir says there, the attract screen's invitation
    std::string invitation;
    std::string moreTime;  // the question before a session is given up
    // said once when a customer who has typed part of an answer stops for a while: never a
    // re-prompt as if nothing had come
    std::string keepTyping;
    std::string goodbye;  // a session given up, or ended by the customer's silence
    std::string yes;      // the labels of a yes/no question's two options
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
    // the on-screen keypad's and keyboard's command keys
    std::string keyCorrect;  // one character back
    std::string keyCancel;   // back out
    std::string keyConfirm;
    // the hand-off screen: what is happening, and a way back
    std::string backToStart;
    std::string handoffStatus;
    std::string handoffWaiting;  // said now and then while the person called comes
    // what an entry expects, in one line under it: {n} places, {min} to {max}
    std::string expectDigits;
    std::string expectRange;
    std::string expectNumber;
    std::string expectCpf;
    std::string expectDate;
    std::string expectDay;
    std::string expectCode;
    // spoken navigation: entering and leaving it, each option with its key ({opcao}, {tecla}),
    // what an entry expects ({esperado}), the welcome and hand-off screens' keys, the keys
    // explained, the privacy curtain (its line is also what the dark screen shows)
    std::string spokenOn;
    std::string spokenOff;
    std::string spokenOption;
    std::string spokenNumbers;  // numbers to choose from: {teclas} "1, 2 ou 3"
    std::string orWord;         // "ou", before the last of a list
    std::string spokenEntry;
    std::string spokenWelcome;
    std::string spokenOffer;  // after the spoken invitation: how to turn spoken navigation on
    std::string spokenHandoff;
    std::string spokenHelp;
    std::string curtainOn;
    std::string curtainOff;
    std::string spokenLit;     // the screen lit in spoken navigation: the next / turns it off
    std::string spokenChoose;  // a menu not answered, in spoken navigation: before its options
    // a call to the terminal's systems: said while it takes long, and when it cannot be made
    // and the script has no way of its own for that
    std::string callWait;
    std::string callFailed;
    std::string callNoCancel;    // why Cancelar is greyed while money moves
    std::string listEmpty;       // a list the host answered empty
    std::string expectMoney;     // under a money entry: {min} and {max} as "R$ 4,40"
    std::string expectMoneyAny;  // … without bounds
    std::string listMore;        // after the items of a list said: "e mais {n}, na tela"
    std::string back;            // a menu's button to the question before it

    // "Você digitou 1 2 3. Está correto?" for `value`.
    std::string readBackOf(const std::string& value) const;
    // `text` with each {name} replaced by its value.
    static std::string filledIn(std::string text,
                                const std::vector<std::pair<std::string, std::string>>& values);
};

// "KEY text" lines, ';' comment lines, UTF-8. InputError naming the file and the line for an
// unknown or repeated key, an empty text or a read-back without {valor}; naming the file for a
// key that is missing.
// With `shipped`, a key missing from `content` (an operator's copy older than the product) takes
// the shipped text, and `warn` is told.
Wording parseWording(std::string_view content, const std::string& file,
                     const Wording* shipped = nullptr, const core::WarningSink& warn = {});
Wording loadWording(const std::filesystem::path& file);
// The operator's `file`, its missing keys from `shippedFile`.
Wording loadWording(const std::filesystem::path& file, const std::filesystem::path& shippedFile,
                    const core::WarningSink& warn);

}  // namespace rosto::dialogue
