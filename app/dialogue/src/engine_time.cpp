// The engine's clock: the customer's time to answer, re-prompts, the question before a session
// is given up, the reset, the hand-off's wait. The times are the caller's: the engine has no
// clock of its own.

#include <algorithm>

#include "rosto/dialogue/engine.hpp"

namespace rosto::dialogue {

void Engine::restartTimers(core::Seconds now) {
    lastAction_ = now;
    lastPrompt_ = now;
    keepTypingSaid_ = false;
}

void Engine::activity(core::Seconds now, bool typing) {
    if (phase_ == Phase::Welcome || phase_ == Phase::Calling) {
        return;  // no time of the customer's runs there
    }
    restartTimers(now);
    typing_ = typing;
}

// Only the timers that this very reply started (set at its decision's time, the value the
// caller gave to handle() or tick()) move; a later action or prompt has timers of its own.
void Engine::promptHeard(core::Seconds decided, core::Seconds now) {
    if (lastPrompt_ == decided) {
        lastPrompt_ = std::max(lastPrompt_, now);
    }
    if (lastAction_ == decided) {
        lastAction_ = std::max(lastAction_, now);
    }
}

std::optional<core::Seconds> Engine::nextDeadline() const {
    if (phase_ == Phase::Welcome) {
        return std::nullopt;
    }
    if (phase_ == Phase::Calling) {
        return callDeadline();  // the customer waits on the host: no timeout of theirs runs
    }
    const Timeouts& t = script_.timeoutsOf(current());
    const core::Seconds reset = lastAction_ + t.reset;
    if (phase_ == Phase::Handoff) {  // the person called is on their way: reassured meanwhile
        return std::min(lastAction_ + t.handoff, lastPrompt_ + t.moreTime);
    }
    if (phase_ == Phase::MoreTime) {
        return reset;
    }
    const core::Seconds moreTime = lastAction_ + t.moreTime;
    if (typing_ && keepTypingSaid_) {
        return std::min(reset, moreTime);  // once in a pause is enough
    }
    return std::min({reset, moreTime, lastPrompt_ + t.reprompt});
}

std::optional<Reply> Engine::tick(core::Seconds now) {
    const auto due = nextDeadline();
    if (!due || now < *due) {
        return std::nullopt;
    }
    if (phase_ == Phase::Calling) {
        return callTick(now);
    }
    const Timeouts& t = script_.timeoutsOf(current());
    if (phase_ == Phase::Handoff) {
        if (now >= lastAction_ + t.handoff) {
            return reset(now, "");
        }
        lastPrompt_ = now;
        return sameScreenSaying(wording_.handoffWaiting);
    }
    if (now >= lastAction_ + t.reset) {
        return reset(now, "");
    }
    if (now >= lastAction_ + t.moreTime) {
        return askMoreTime(now);
    }
    if (typing_) {  // part of the answer is there: a word to go on, once, the question kept
        keepTypingSaid_ = true;
        lastPrompt_ = now;
        Reply r = sameScreenSaying(wording_.keepTyping);
        r.said = Reply::Said::KeepTyping;
        return r;
    }
    return reprompt(current().noinput, noinputCount_, now, true);
}

// The screen shown last, kept as it is (what was typed stays), with `words` said over it; none
// of the last reply's one-off effects again (a call, slots cleared, nodes entered).
Reply Engine::sameScreenSaying(const std::string& words) const {
    Reply r = last_;
    r.say = words;
    r.personal = false;
    r.slotsCleared = false;
    r.entered.clear();
    r.callProblem.clear();
    r.call.reset();
    r.cancelCall = false;
    r.stopSpeech = false;
    r.said = Reply::Said::Answer;
    return r;
}

Reply Engine::askMoreTime(core::Seconds now) {
    phase_ = Phase::MoreTime;  // a pending confirmation is asked again after a Sim
    lastPrompt_ = now;
    Reply r;
    r.node = node_;
    r.screen = Reply::Screen::Menu;
    r.say = r.caption = wording_.moreTime;
    r.choices = yesNoChoices();
    r.said = Reply::Said::MoreTime;
    last_ = r;
    return r;
}

}  // namespace rosto::dialogue
