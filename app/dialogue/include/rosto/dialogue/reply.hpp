#pragma once

// What the attendant does next, as the engine decides it and the kiosk shows and says it: the
// screen, the words said and shown, the choices, the entry asked for, a call to the host; and
// what a reply means beside the engine (reply.cpp): the caption's span of a spoken word, what an
// entry expects, which questions are buttons.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rosto/dialogue/host.hpp"
#include "rosto/dialogue/script.hpp"

namespace rosto::dialogue {

struct Wording;

struct Choice {
    std::string key;
    std::string label;
    bool available = true;  // false: taken this session (a node's `taken`), shown greyed
};

struct InputRequest {
    InputKind kind = InputKind::Digits;
    int length = 0;
    bool secret = false;
    std::optional<long long> min, max;  // digits: the value's range
};

// What an entry expects, in the customer's words: "6 números", "Um número de 1 a 9".
std::string expectationOf(const InputRequest& input, const Wording& wording);

// A stretch where what is said and what is shown differ (a secret said "com final 2 5" and
// shown "•••25", a CPF said by its digits): bytes into Reply::say and Reply::caption.
struct TextPiece {
    size_t sayOffset = 0, sayLength = 0;
    size_t captionOffset = 0, captionLength = 0;
};

struct Reply {
    // Waiting: a call to the host (or a device) is under way; only Cancelar does anything.
    enum class Screen { Welcome, Menu, Input, Message, Handoff, Waiting };
    Screen screen = Screen::Welcome;
    std::string node;                  // the node now current ("" on the welcome screen)
    std::vector<std::string> entered;  // every node entered for this reply, in order
    std::string say;                   // to speak; secret slots only as their last digits
    std::string caption;               // to show while it is spoken; secret slots masked •••
    std::vector<TextPiece> pieces;     // where say and caption differ, in order; elsewhere they
                                       // are the same text, byte for byte
    std::vector<Choice> choices;
    std::optional<InputRequest> input;
    bool bargeIn = true;  // the customer may interrupt this speech
    // Why these words: an answer to what the customer did, the question asked again (no answer,
    // or a wrong one), a word to go on with an entry left half typed, "Precisa de mais tempo?".
    enum class Said { Answer, Again, KeepTyping, MoreTime };
    Said said = Said::Answer;
    // a screen of buttons past the start offers Cancelar beside them: a way back by touch, as
    // the keypad's red key is
    bool wayBack = false;
    // a question before this one to go back to: Voltar, shown (greyed when false) on such a
    // screen with room for it, so that each screen keeps one layout whatever the way to it
    bool previous = false;
    // Waiting: Cancelar gives the call up; false during a step that commits money (greyed)
    bool cancellable = true;
    bool stopSpeech = false;    // answer to a barge-in that the node allows
    bool slotsCleared = false;  // privacy: nothing of the customer is kept
    bool personal = false;      // `say` carries something of the customer (a slot, a read-back)
    std::optional<HostRequest> call;  // to start now; its answer goes to Engine::answered
    bool cancelCall = false;          // the call under way is given up (timeout, Cancelar)
    std::string callProblem;          // why a call went its error way, for the log
};

// The caption's bytes for the bytes [offset, offset + length) of `reply.say` (a word being
// spoken), so the word lit on the screen is the one heard, after a secret value as before it.
std::pair<size_t, size_t> captionSpanOf(const Reply& reply, size_t offset, size_t length);

// A question with so few answers that they are offered as buttons: a range of at most eight
// one-digit numbers (bags 0-3); the keypad for more (passengers 1-9).
bool answeredByButtons(const Ask& ask);

}  // namespace rosto::dialogue
