// The engine at a call to the terminal's systems: the request it makes, what it does while the
// host is asked, and where the answer leads.

#include <algorithm>
#include <cstdio>
#include <iterator>

#include "input.hpp"
#include "rosto/core/text.hpp"
#include "rosto/dialogue/engine.hpp"
#include "rosto/dialogue/format.hpp"
#include "rosto/dialogue/placeholders.hpp"

namespace rosto::dialogue {

namespace {

bool plainName(const std::string& name) {
    return !name.empty() && name.size() <= kMaxNameCharacters &&
           std::all_of(name.begin(), name.end(), [](char c) {
               return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
           });
}

// A value that a format must write but cannot: "" when every format fits.
std::string unwritable(const std::string& what, const std::string& value,
                       const std::set<Format>& formats) {
    for (const Format f : formats) {
        if (f != Format::Plain && f != Format::List && !formatValue(f, value)) {
            return what + " '" + core::text::oneLine(value, 40) + "' cannot be written as " +
                   formatName(f) + " (accepted: " + acceptedForms(f) + ")";
        }
    }
    return {};
}

}  // namespace

// Why an answer cannot be used, "" when it can: a host is another system, and what it sends is
// checked as any input is, before any of it is shown or said.
std::string Engine::contractProblem(const Node& node, const HostAnswer& a) const {
    const Call& call = *node.call;
    if (!plainName(a.outcome)) {
        return "the host answered an outcome that is not a name";
    }
    if (a.values.size() + a.lists.size() > kMaxHostValues) {
        return "the host answered more than " + std::to_string(kMaxHostValues) + " values";
    }
    for (const auto& [name, value] : a.values) {
        if (!plainName(name) || value.size() > kMaxValueCharacters) {
            return "the host answered a value '" + name.substr(0, kMaxNameCharacters) +
                   "' that is not a name or is longer than " + std::to_string(kMaxValueCharacters) +
                   " bytes";
        }
    }
    for (const auto& [name, items] : a.lists) {
        if (!plainName(name) || items.size() > kMaxListItems) {
            return "the host answered a list '" + name.substr(0, kMaxNameCharacters) +
                   "' with more than " + std::to_string(kMaxListItems) + " items";
        }
    }
    const auto brought = node.onReceive.find(a.outcome);
    const std::vector<std::string>& receive = a.outcome == kOutcomeOk ? call.receive
                                              : brought != node.onReceive.end()
                                                  ? brought->second
                                                  : std::vector<std::string>{};
    const std::string answerTo = "the host's " + a.outcome + " answer to '" + call.service + "'";
    for (const auto& name : receive) {
        const auto v = a.values.find(name);
        const auto l = a.lists.find(name);
        if (v == a.values.end() && l == a.lists.end()) {
            return answerTo + " lacks '" + name + "'";
        }
        const auto f = formatsOf_.find(name);
        const bool saidAsList = f != formatsOf_.end() && f->second.count(Format::List) > 0;
        const bool saidAsValue =
            f != formatsOf_.end() && std::any_of(f->second.begin(), f->second.end(), [](Format x) {
                return x != Format::List && x != Format::Count;
            });
        if (v != a.values.end() && saidAsList) {
            return answerTo + ": '" + name + "' is a value where the script says a list";
        }
        if (l != a.lists.end() && saidAsValue) {
            return answerTo + ": '" + name + "' is a list where the script says a value";
        }
        if (v != a.values.end() && f != formatsOf_.end()) {
            if (auto p = unwritable("values." + name, fromSecret(v->second), f->second);
                !p.empty()) {
                return answerTo + ": " + p;
            }
        }
        const auto format = script_.lists.find(name);
        const std::vector<Placeholder> fields = format != script_.lists.end()
                                                    ? scanPlaceholders(format->second.item).found
                                                    : std::vector<Placeholder>{};
        for (size_t i = 0; l != a.lists.end() && i < l->second.size(); ++i) {
            const std::string item = "lists." + name + "[" + std::to_string(i) + "]";
            for (const auto& p : fields) {
                if (!l->second[i].count(p.name)) {
                    return answerTo + ": " + item + " has no '" + p.name +
                           "' (the list's item says it)";
                }
            }
            for (const auto& [field, value] : l->second[i]) {
                const auto ff = fieldFormatsOf_.find(name + "." + field);
                if (ff == fieldFormatsOf_.end()) {
                    continue;
                }
                if (auto p = unwritable(item + "." + field, fromSecret(value), ff->second);
                    !p.empty()) {
                    return answerTo + ": " + p;
                }
            }
        }
    }
    return {};
}

// The host's own words go to the journal; what the customer typed never does, however the host
// wrote it ("516297", "516.297").
std::string Engine::withoutCustomerData(const std::string& hostMessage) const {
    const std::string messageDigits = onlyDigits(hostMessage);
    for (const auto& [name, value] : slots_) {
        if ((!typedSlots_.count(name) && !secretSlots_.count(name)) || value.size() < 3) {
            continue;  // a one- or two-character answer ("2", "S") identifies no one
        }
        // compared where they are, in secret memory (its blocks are wiped when given back): no
        // copy of them to free unwiped
        SecretString typedDigits = secretHolder();
        std::copy_if(value.begin(), value.end(), std::back_inserter(typedDigits),
                     [](char c) { return c >= '0' && c <= '9'; });
        const bool found =
            hostMessage.find(value.data(), 0, value.size()) != std::string::npos ||
            (typedDigits.size() >= 4 &&
             messageDigits.find(typedDigits.data(), 0, typedDigits.size()) != std::string::npos);
        if (found) {
            return "the host answered error (the host's message held the customer's data)";
        }
    }
    return hostMessage;
}

std::optional<std::uint64_t> Engine::awaitedCall() const {
    if (phase_ != Phase::Calling) {
        return std::nullopt;
    }
    return callId_;
}

HostRequest Engine::requestOf(const Node& n, const SecretSlots& slots) const {
    const Call& call = *n.call;
    HostRequest request;
    request.kind = call.kind;
    request.service = call.service;
    request.idempotent = call.idempotent;
    request.timeout = call.timeout;
    for (const auto& slot : call.send) {
        if (const auto it = slots.find(slot); it != slots.end()) {
            request.sent[slot] = it->second;
            if (moneySlots_.count(slot)) {  // typed or set by a button ("20,00"): "20.00"
                std::string value = fromSecret(it->second);
                if (const auto c = centavosOf(value)) {
                    request.sent[slot] = toSecret(decimalOf(*c));
                }
                wipe(value);
            }
            request.secret = request.secret || secretSlots_.count(slot) > 0;
        }
    }
    return request;
}

HostRequest Engine::requestFor(const Node& n) {
    HostRequest request = requestOf(n, slots_);
    request.id = ++callId_;
    request.session = session_;
    callStarted_ = lastPrompt_;
    waitSaid_ = false;
    phase_ = Phase::Calling;
    return request;
}

// No way of the script's own for an error: the attendant apologises and calls a person.
Reply Engine::callFailed(const Node& n, const std::string& problem, core::Seconds now) {
    (void)now;
    Reply r;
    r.node = n.name;
    r.screen = Reply::Screen::Handoff;
    r.say = r.caption = wording_.callFailed;
    r.callProblem = problem;
    forget();
    r.slotsCleared = true;
    phase_ = Phase::Handoff;
    last_ = r;
    return r;
}

namespace {

// "ok, falha_credito and error": the ways a node has, for a log line about one it has not.
std::string waysOf(const Node& n) {
    std::vector<std::string> ways{kOutcomeOk};
    for (const auto& [outcome, _] : n.on) {
        if (outcome != kOutcomeOk) {
            ways.push_back(outcome);
        }
    }
    std::string out;
    for (size_t i = 0; i < ways.size(); ++i) {
        out += (i == 0 ? "" : i + 1 < ways.size() ? ", " : " and ") + ways[i];
    }
    return out;
}

}  // namespace

std::string Engine::answerProblem(const Node& n, const HostAnswer& answer) const {
    if (isFailure(answer.outcome)) {
        return answer.outcome == kOutcomeError
                   ? (answer.problem.empty() ? "the host answered error" : answer.problem)
                   : answer.outcome + ": " + answer.problem;
    }
    if (std::string problem = contractProblem(n, answer); !problem.empty()) {
        return problem;
    }
    if (answer.outcome != kOutcomeOk && !n.on.count(answer.outcome)) {
        return "the host answered '" + answer.outcome + "', which node '" + n.name +
               "' has no way for (its ways: " + waysOf(n) + ")";
    }
    return {};
}

std::optional<Reply> Engine::answered(std::uint64_t id, const HostAnswer& answer,
                                      core::Seconds now) {
    if (phase_ != Phase::Calling || id != callId_) {
        return std::nullopt;
    }
    const Node& n = current();
    std::string outcome = answer.outcome;
    std::string problem;
    if (isFailure(outcome)) {
        problem = withoutCustomerData(answer.problem);
    } else if (problem = answerProblem(n, answer); !problem.empty()) {
        outcome = kOutcomeInvalid;
    } else {
        // only what the script said this outcome brings: a host cannot overwrite what the
        // customer typed
        const auto brought = n.onReceive.find(outcome);
        for (const auto& name : outcome == kOutcomeOk          ? n.call->receive
                                : brought != n.onReceive.end() ? brought->second
                                                               : std::vector<std::string>{}) {
            if (const auto v = answer.values.find(name); v != answer.values.end()) {
                slots_[name] = v->second;
            }
            if (const auto l = answer.lists.find(name); l != answer.lists.end()) {
                lists_[name] = l->second;
            }
        }
    }
    restartTimers(now);
    phase_ = Phase::Waiting;
    if (const auto way = n.on.find(outcome); way != n.on.end()) {
        Reply r = enter(way->second, now);
        r.callProblem = problem;
        return r;
    }
    if (outcome == kOutcomeOk) {
        return enter(n.next, now);
    }
    // After a call that changes something, no answer in time or one that breaks the contract
    // leaves it unknown whether the money moved: a person looks, unless the script has a way
    // of its own for it. Its error way (a refund's words, often) would be a guess.
    const bool stateUnknown = n.call->kind == Call::Kind::Call && !n.call->idempotent &&
                              (outcome == kOutcomeTimeout || outcome == kOutcomeInvalid);
    if (const auto way = n.on.find(kOutcomeError); way != n.on.end() && !stateUnknown) {
        Reply r = enter(way->second, now);
        r.callProblem = problem.empty() ? "the host answered error" : problem;
        return r;
    }
    return callFailed(
        n,
        (problem.empty() ? std::string("the host answered error") : problem) +
            (stateUnknown ? "; '" + n.call->service + "' may have acted: an attendant is called"
                          : ""),
        now);
}

std::optional<core::Seconds> Engine::callDeadline() const {
    const Node& n = current();
    const core::Seconds timeout = callStarted_ + n.call->timeout;
    if (n.call->kind == Call::Kind::Wait) {
        // what the customer should do, said again now and then while the device waits
        return std::min(timeout, lastPrompt_ + script_.timeoutsOf(n).reprompt);
    }
    return waitSaid_ ? timeout : std::min(timeout, callStarted_ + kCallWaitSay);
}

Reply Engine::callTick(core::Seconds now) {
    const Node& n = current();
    if (now >= callStarted_ + n.call->timeout) {
        char seconds[32];
        std::snprintf(seconds, sizeof seconds, "%g", n.call->timeout.count());
        const std::string who = n.call->kind == Call::Kind::Wait
                                    ? "the device (" + n.call->service + ") gave no answer in "
                                    : "the host gave no answer to " + n.call->service + " in ";
        Reply r = *answered(callId_, hostError(who + seconds + " s", kOutcomeTimeout), now);
        r.cancelCall = true;
        return r;
    }
    lastPrompt_ = now;
    std::string text;
    if (n.call->kind == Call::Kind::Wait) {
        text = nextAlternative(n, n.say, "say");
    } else {
        waitSaid_ = true;
        text = n.waitSay.empty() ? wording_.callWait : nextAlternative(n, n.waitSay, "wait_say");
    }
    Reply r = present(n, text, {});
    last_ = r;
    return r;
}

// Cancelar while the host is asked: where the script says (`on: cancelled`), else the start;
// never during a step that commits money (`cancel: false`), which the host finishes.
Reply Engine::cancelDuringCall(const Node& n, core::Seconds now) {
    if (!n.call->cancellable) {
        return sameScreenSaying(wording_.callNoCancel);
    }
    phase_ = Phase::Waiting;
    Reply r;
    if (const auto way = n.on.find(kOutcomeCancelled); way != n.on.end()) {
        r = enter(way->second, now);
    } else {
        forget();
        r = enter(script_.start, now);
        r.slotsCleared = true;
    }
    r.cancelCall = true;
    last_ = r;
    return r;
}

Reply Engine::duringCall(const Event& event, core::Seconds now) {
    if (event.kind == Event::Kind::Cancel) {
        return cancelDuringCall(current(), now);
    }
    Reply r = last_;  // nothing but Cancelar does anything while the host is asked
    r.say.clear();
    r.stopSpeech = event.kind == Event::Kind::BargeIn && last_.bargeIn;
    if (event.kind == Event::Kind::Repeat) {
        return last_;
    }
    return r;
}

namespace {

// Items joined as said: "a e b", or "a, b, e c" when an item has commas of its own; with a
// list's own separator "a; b; e c".
std::string joined(const std::vector<std::string>& items, const std::string& separator) {
    const bool commas = std::any_of(items.begin(), items.end(), [](const std::string& i) {
        return i.find(',') != std::string::npos;
    });
    const std::string between = separator.empty() ? ", " : separator;
    const std::string last = !separator.empty() ? separator + "e " : commas ? ", e " : " e ";
    std::string out;
    for (size_t i = 0; i < items.size(); ++i) {
        if (i > 0) {
            out += i + 1 < items.size() ? between : last;
        }
        out += items[i];
    }
    return out;
}

}  // namespace

std::pair<std::string, std::string> Engine::listSaidAndShown(const std::string& name) const {
    const auto format = script_.lists.find(name);
    const auto list = lists_.find(name);
    if (format == script_.lists.end() || list == lists_.end()) {
        return {};
    }
    if (list->second.empty()) {  // never "foram: ."
        const std::string none =
            format->second.ifEmpty.empty() ? wording_.listEmpty : format->second.ifEmpty;
        return {none, none};
    }
    const PlaceholderScan scan = scanPlaceholders(format->second.item);
    std::vector<std::string> items;
    for (const SecretSlots& fields : list->second) {
        std::string text;
        size_t from = 0;
        for (const auto& p : scan.found) {
            text += format->second.item.substr(from, p.offset - from);
            from = p.offset + p.length;
            if (const auto f = fields.find(p.name); f != fields.end()) {
                const std::string value = fromSecret(f->second);
                text += formatValue(p.format, value).value_or(value);
            }
        }
        items.push_back(text + format->second.item.substr(from));
    }
    const auto firstOf = [&](size_t count) {
        const size_t n = std::min(count, items.size());
        std::string text =
            joined({items.begin(), items.begin() + static_cast<long>(n)}, format->second.join);
        if (n < items.size()) {
            text += " " +
                    Wording::filledIn(wording_.listMore, {{"n", std::to_string(items.size() - n)}});
        }
        return text;
    };
    return {firstOf(wholeLists_ ? kMaxShownItems : format->second.sayAtMost),
            firstOf(kMaxShownItems)};
}

}  // namespace rosto::dialogue
