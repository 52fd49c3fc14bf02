#pragma once

// The dialogue engine: fed what the customer does (and the time), it answers with what the
// attendant does next. No clock, no screen, no audio of its own: the same events at the same
// times give the same replies, so a whole dialogue is a unit test.

#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "rosto/dialogue/script.hpp"
#include "rosto/dialogue/secret.hpp"
#include "rosto/dialogue/wording.hpp"

namespace rosto::dialogue {

struct Event {
    enum class Kind {
        Arrive,   // a touch on the welcome screen: a customer is there
        Key,      // an option's key (a digit, a side key's option, 1 = Sim / 2 = Não)
        Input,    // what was typed, confirmed with Enter
        BargeIn,  // a touch or key while the attendant speaks
        Repeat,   // "Repetir"
        Cancel,   // the red key: back to the start, every slot cleared
    };
    Kind kind = Kind::Arrive;
    std::string value;
};

struct Choice {
    std::string key;
    std::string label;
};

struct InputRequest {
    InputKind kind = InputKind::Digits;
    int length = 0;
    bool secret = false;
};

struct Reply {
    enum class Screen { Welcome, Menu, Input, Message, Handoff };
    Screen screen = Screen::Welcome;
    std::string node;                  // the node now current ("" on the welcome screen)
    std::vector<std::string> entered;  // every node entered for this reply, in order
    std::string say;                   // to speak; secret slots only as their last digits
    std::string caption;               // to show while it is spoken; secret slots masked •••
    std::vector<Choice> choices;
    std::optional<InputRequest> input;
    bool bargeIn = true;        // the customer may interrupt this speech
    bool stopSpeech = false;    // answer to a barge-in that the node allows
    bool slotsCleared = false;  // privacy: nothing of the customer is kept
    bool personal = false;      // `say` carries something of the customer (a slot, a read-back)
};

class Engine {
  public:
    // `localHour` gives the hour (0-23) for {saudacao}; the kiosk passes the terminal's clock,
    // tests a fixed hour.
    // `script` and `wording` must outlive the engine and its copies.
    Engine(const Script& script, const Wording& wording, std::function<int()> localHour);

    // What the customer did at `nowS` (seconds on the caller's clock).
    Reply handle(const Event& event, double nowS);
    // Time passing: the reply when a timeout falls due by `nowS` (re-prompt, "Precisa de mais
    // tempo?", reset), nothing otherwise.
    std::optional<Reply> tick(double nowS);
    // The reply decided at `decidedS` has been spoken to its end at `nowS`: the timers it started
    // start again now, so the customer's time to answer does not run while the question is still
    // being asked (a long prompt would otherwise be re-prompted as soon as it ends).
    void promptHeard(double decidedS, double nowS);
    // When the next timeout falls due (nullopt on the welcome screen).
    std::optional<double> nextDeadline() const;

    // Inspection, for tests and the text runner.
    const SecretSlots& slots() const { return slots_; }
    const std::string& currentNode() const { return node_; }
    bool onWelcomeScreen() const { return phase_ == Phase::Welcome; }
    // The customer is at a question with a secret answer (asked, confirming it, or asked whether
    // they need more time): whatever they type now is to be masked.
    bool atSecretQuestion() const;

  private:
    enum class Phase { Welcome, Waiting, Confirming, MoreTime, Handoff };

    Reply enter(std::string name, double nowS, std::string prefix = {});
    Reply present(const Node& node, const std::string& text, std::string caption);
    Reply reset(double nowS, const std::string& farewell);
    Reply reprompt(const Speech& escalation, int& count, double nowS);
    Reply accept(const Node& node, const std::string& value, double nowS);
    Reply confirmQuestion(const Node& node);
    struct Rendered {
        std::string say, caption;
        bool personal = false;  // a slot's value is in it
    };
    Rendered render(const std::string& text) const;
    Reply welcome() const;
    std::string nextAlternative(const Node& node, const Speech& speech, const std::string& which);
    const Node& current() const;
    void restartTimers(double nowS);

    Reply atWelcome(const Event& event, double nowS);
    Reply moreTimeAnswered(const Node& n, const std::string& value, double nowS);
    Reply confirmationAnswered(const Node& n, const std::string& value, double nowS);
    Reply nodeAnswered(const Node& n, const std::string& value, double nowS);
    std::string secretSpoken(const std::string& value) const;
    std::string secretShown(const std::string& value) const;
    std::vector<Choice> yesNoChoices() const;

    const Script& script_;
    const Wording& wording_;
    std::set<std::string> secretSlots_;  // slots some question marks secret
    std::function<int()> localHour_;
    Phase phase_ = Phase::Welcome;
    std::string node_;
    SecretSlots slots_;
    SecretString pending_;  // a value read back for confirmation
    int noinputCount_ = 0;
    int nomatchCount_ = 0;
    std::map<std::string, size_t> turns_;  // alternatives said so far, per node and speech
    double lastActionS_ = 0;
    double lastPromptS_ = 0;
    Reply last_;
};

}  // namespace rosto::dialogue
