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

#include "rosto/core/clock.hpp"
#include "rosto/dialogue/format.hpp"
#include "rosto/dialogue/host.hpp"
#include "rosto/dialogue/input_kind.hpp"
#include "rosto/dialogue/reply.hpp"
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
        Back,     // Voltar: the question before this one, asked again
    };
    Kind kind = Kind::Arrive;
    std::string value;
};

// A call taking longer than this is covered by "Um momento, por favor.".
inline constexpr core::Seconds kCallWaitSay{0.8};

class Engine {
  public:
    // `localHour` gives the hour (0-23) for {saudacao}; the kiosk passes the terminal's clock,
    // tests a fixed hour.
    // `script` and `wording` must outlive the engine and its copies.
    Engine(const Script& script, const Wording& wording, std::function<int()> localHour);

    // What the customer did at `now` (seconds on the caller's clock).
    Reply handle(const Event& event, core::Seconds now);
    // Time passing: the reply when a timeout falls due by `now` (re-prompt, "Precisa de mais
    // tempo?", reset), nothing otherwise.
    std::optional<Reply> tick(core::Seconds now);
    // The reply decided at `decided` has been spoken to its end at `now`: the timers it started
    // start again now, so the customer's time to answer does not run while the question is still
    // being asked (a long prompt would otherwise be re-prompted as soon as it ends).
    void promptHeard(core::Seconds decided, core::Seconds now);
    // The customer does something that is not yet an answer (a key typed into the entry, a
    // correction, the keys' help): their time to answer starts again. `typing`: part of an
    // answer is typed, which silence never re-prompts as unanswered (once "Continue
    // digitando…", then the question before the session is given up) nor hands off.
    void activity(core::Seconds now, bool typing);
    // A customer who cannot see the screen hears every item of a list it shows, not only the
    // script's say_at_most and "e mais 3, na tela".
    void sayWholeLists(bool whole) { wholeLists_ = whole; }
    // When the next timeout falls due (nullopt on the welcome screen).
    std::optional<core::Seconds> nextDeadline() const;
    // The host's answer to the call `id` (Reply::call), at `now`: the node its outcome leads
    // to; nothing when that call is no longer awaited (given up, or an older one).
    std::optional<Reply> answered(std::uint64_t id, const HostAnswer& answer, core::Seconds now);
    // The call the engine awaits an answer to, if any.
    std::optional<std::uint64_t> awaitedCall() const;
    // Why the host's `answer` to the call of `node` breaks the contract as this script reads it
    // (what it must bring, what its sentences can write, a way for its outcome): "" when it
    // does not. What `answered` checks first; `rosto host-check` asks it of a host's answers.
    std::string answerProblem(const Node& node, const HostAnswer& answer) const;
    // The request the call of `node` makes with `slots` as they would be (no id, no session):
    // its sent slots in the form the host is sent them, and whether a secret is among them.
    HostRequest requestOf(const Node& node, const SecretSlots& slots) const;

    // What `node` shows when it is entered (its first sentence, the slots as they are now),
    // without entering it: for a layout printed node by node.
    Reply preview(const Node& node) const;

    // Inspection, for tests and the text runner.
    const SecretSlots& slots() const { return slots_; }
    const std::string& currentNode() const { return node_; }
    bool onWelcomeScreen() const { return phase_ == Phase::Welcome; }
    // The customer is at a question with a secret answer (asked, confirming it, or asked whether
    // they need more time): whatever they type now is to be masked.
    bool atSecretQuestion() const;

  private:
    enum class Phase { Welcome, Waiting, Confirming, MoreTime, Handoff, Calling };

    Reply enter(std::string name, core::Seconds now);
    struct Rendered {
        std::string say, caption;
        bool personal = false;  // a slot's value is in it
        std::vector<TextPiece> pieces;
        // `next` after this, a space between them.
        void append(const Rendered& next);
    };
    Reply present(const Node& node, const std::string& text, const Rendered& prefix) const;
    Reply reset(core::Seconds now, const std::string& farewell);
    void forget();
    // `silence`: the customer said nothing; after the last escalation they are asked whether
    // they need more time (the node's `fail` follows wrong answers only).
    Reply reprompt(const Speech& escalation, int& count, core::Seconds now, bool silence);
    Reply askMoreTime(core::Seconds now);
    Reply sameScreenSaying(const std::string& words) const;
    Reply accept(const Node& node, const std::string& value, core::Seconds now);
    Reply confirmQuestion(const Node& node);
    Rendered render(const std::string& text) const;
    Reply welcome() const;
    std::string nextAlternative(const Node& node, const Speech& speech, const std::string& which);
    const Node& current() const;
    void restartTimers(core::Seconds now);

    Reply atWelcome(const Event& event, core::Seconds now);
    Reply moreTimeAnswered(const Node& n, const std::string& value, core::Seconds now);
    Reply confirmationAnswered(const Node& n, const std::string& value, core::Seconds now);
    Reply nodeAnswered(const Node& n, const std::string& value, core::Seconds now);
    std::string secretSpoken(const std::string& value) const;
    std::string secretShown(const std::string& value) const;
    std::string contractProblem(const Node& node, const HostAnswer& answer) const;
    Reply cancelDuringCall(const Node& n, core::Seconds now);
    std::string withoutCustomerData(const std::string& hostMessage) const;
    std::vector<Choice> yesNoChoices() const;
    HostRequest requestFor(const Node& n);
    Reply callFailed(const Node& n, const std::string& problem, core::Seconds now);
    Reply duringCall(const Event& event, core::Seconds now);
    bool isTaken(const Option& o) const;  // it would set a slot to a value taken this session
    Reply callTick(core::Seconds now);
    std::optional<core::Seconds> callDeadline() const;
    // {name:list}: its first items said, more of them shown.
    std::pair<std::string, std::string> listSaidAndShown(const std::string& name) const;

    const Script& script_;
    const Wording& wording_;
    std::set<std::string> secretSlots_;  // slots some question (or a call's secret:) masks
    std::set<std::string> typedSlots_;   // slots a question asks: the customer's own words
    std::set<std::string> moneySlots_;   // slots a money question asks: sent as "30.00"
    // how the sentences write each name (a host's value, a list item's field): a value a host
    // sends must fit every one of them
    std::map<std::string, std::set<Format>> formatsOf_, fieldFormatsOf_;
    std::function<int()> localHour_;
    Phase phase_ = Phase::Welcome;
    std::string node_;
    SecretSlots slots_;
    SecretString pending_ = secretHolder();  // a value read back for confirmation
    int noinputCount_ = 0;
    int nomatchCount_ = 0;
    bool typing_ = false;                  // part of an answer is typed (activity())
    bool keepTypingSaid_ = false;          // "Continue digitando…" said in this pause
    std::map<std::string, size_t> turns_;  // alternatives said so far, per node and speech
    core::Seconds lastAction_{};
    core::Seconds lastPrompt_{};
    std::uint64_t callId_ = 0;   // the call awaited, in Phase::Calling
    std::uint64_t session_ = 0;  // customers so far
    core::Seconds callStarted_{};
    bool waitSaid_ = false;
    std::map<std::string, HostList> lists_;  // lists the host answered, for {name:list}
    // the questions asked since the session began or the host last acted for it, in order:
    // Voltar's way back, which never goes behind a call (what the host did is done)
    std::vector<std::string> asked_;
    // slot values no longer to be had this session (a node's `taken`): the options setting them
    // greyed
    std::map<std::string, std::set<std::string>> taken_;
    bool wholeLists_ = false;
    Reply last_;
};

}  // namespace rosto::dialogue
