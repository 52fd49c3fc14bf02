#include "host_checks.hpp"

#include <algorithm>
#include <cstdio>

#include "rosto/dialogue/format.hpp"
#include "rosto/dialogue/host.hpp"

namespace rosto::dialogue::host_checks {

namespace {

void error(std::vector<Diagnostic>& out, const Position& at, const std::string& message) {
    out.push_back({Diagnostic::Severity::Error, at, message});
}
void warning(std::vector<Diagnostic>& out, const Position& at, const std::string& message) {
    out.push_back({Diagnostic::Severity::Warning, at, message});
}

std::string refused(const Format f) {
    return std::string("cannot be written as ") + formatName(f) +
           " (accepted: " + acceptedForms(f) + ")";
}

// "50 s", "0.8 s"
std::string secondsOf(core::Seconds s) {
    char text[32];
    std::snprintf(text, sizeof text, "%g s", s.count());
    return text;
}

// The ways a call's node names: the kiosk's own outcomes where they can happen, what each
// brings, and its secrets among what it receives.
void checkWays(const Node& n, const std::string& where, std::vector<Diagnostic>& out) {
    const Call& c = *n.call;
    if (const auto way = n.onAt.find(kOutcomeCancelled); way != n.onAt.end() && !c.cancellable) {
        error(out, way->second,
              where +
                  ": on: cancelled is never taken: the call says cancel: false (Cancelar "
                  "is greyed while it runs)");
    }
    for (const auto& [outcome, _] : n.onReceive) {
        const auto at = n.onAt.count(outcome) ? n.onAt.at(outcome) : n.onGiven;
        if (outcome == kOutcomeOk) {
            error(out, at,
                  where + ": what an ok answer brings is the call's receive: (write it there)");
        } else if (isFailure(outcome) || outcome == kOutcomeCancelled) {
            error(out, at,
                  where + ": on: " + outcome +
                      " brings nothing: the host named no outcome (only its own outcomes "
                      "have receive:)");
        }
    }
    for (const auto& name : c.secret) {
        const bool received =
            std::find(c.receive.begin(), c.receive.end(), name) != c.receive.end() ||
            std::any_of(n.onReceive.begin(), n.onReceive.end(), [&](const auto& o) {
                return std::find(o.second.begin(), o.second.end(), name) != o.second.end();
            });
        if (!received) {
            error(out, c.at,
                  where + ": secret: '" + name +
                      "' is not received (secret masks what the call's receive: brings)");
        }
    }
    const bool changes = c.kind == Call::Kind::Call && !c.idempotent;
    if (changes && n.on.count(kOutcomeError) && !n.on.count(kOutcomeInvalid)) {
        warning(out, n.onAt.at(kOutcomeError),
                where + ": '" + c.service +
                    "' changes something (it is not idempotent): an answer that breaks the "
                    "contract, or none in time, leaves unknown what it did, and goes to an "
                    "attendant, not the error way; give on: { invalid: NODE, timeout: NODE } "
                    "for a way that says so");
    }
}

}  // namespace

void checkCall(const Script& s, const Node& n, const std::string& where,
               std::vector<Diagnostic>& out) {
    if (!n.call) {
        if (!n.on.empty()) {
            error(out, n.onGiven,
                  where +
                      ": on: branches by a call's outcome; the node makes no call (give "
                      "call: or wait:)");
        }
        if (!n.waitSay.empty()) {
            error(out, n.waitSay.at.front(),
                  where + ": wait_say is said during a call; the node makes no call");
        }
        return;
    }
    const Call& c = *n.call;
    if (!n.options.empty() || n.ask || n.handoff || n.end) {
        error(out, c.at,
              where +
                  ": a node that makes a call goes on by its answer; it takes no options, "
                  "ask, handoff or end (put them in the nodes it leads to)");
    }
    if (n.next.empty() && !n.on.count("ok")) {
        error(out, c.at, where + ": a call needs next (where an ok answer leads)");
    }
    checkWays(n, where, out);
    if (!s.dataFile.empty() && !s.demoAnswers.count(c.service)) {
        warning(out, c.at,
                where + ": the demo data (" + s.dataFile + ") has no answers for '" + c.service +
                    "': without a host the call goes its error way (give services: " + c.service +
                    ": in the data file)");
    }
    if (const auto answers = s.demoAnswers.find(c.service); answers != s.demoAnswers.end()) {
        for (const auto& a : answers->second) {
            // with a timeout way of its own, a late demo answer is how that way is tried
            if (a.delay > c.timeout && !n.on.count(kOutcomeTimeout)) {
                warning(out, a.at,
                        "the demo answer '" + a.outcome + "' of " + c.service + " comes after " +
                            secondsOf(a.delay) + ", past the timeout_s of node '" + n.name + "' (" +
                            secondsOf(c.timeout) + "): the call is given up before it");
            }
            if (a.outcome != "ok" && a.outcome != "error" && !n.on.count(a.outcome)) {
                warning(out, a.at,
                        "the demo answer '" + a.outcome + "' of " + c.service +
                            " has no way in node '" + n.name + "' (on: { " + a.outcome +
                            ": NODE }): it goes the error way");
            }
        }
    }
}

void checkReceived(const Script& s, const Placeholder& p, const std::string& written,
                   const Position& at, const std::vector<const Call*>& calls,
                   std::set<std::string>& told, std::vector<Diagnostic>& out) {
    for (const Call* c : calls) {
        const auto answers = s.demoAnswers.find(c->service);
        if (answers == s.demoAnswers.end()) {
            continue;
        }
        for (const auto& a : answers->second) {
            const auto v = a.values.find(p.name);
            if (v != a.values.end() && !formatValue(p.format, v->second)) {
                const std::string message = written + ": the demo answer of " + c->service +
                                            " at line " + std::to_string(a.at.line) + " gives '" +
                                            v->second + "', which " + refused(p.format);
                // one bad value is one problem, told where it is first written, not at every
                // sentence that writes it the same way
                if (told.insert(message).second) {
                    error(out, at, message);
                }
            }
        }
    }
}

void checkLists(const Script& s, std::vector<Diagnostic>& out) {
    std::set<std::string> told;
    for (const auto& [name, f] : s.lists) {
        const PlaceholderScan scan = scanPlaceholders(f.item);
        if (scan.problem) {
            error(out, f.itemAt, "list " + name + ": " + *scan.problem);
            continue;
        }
        for (const auto& [service, answers] : s.demoAnswers) {
            for (const auto& a : answers) {
                const auto items = a.lists.find(name);
                for (size_t i = 0; items != a.lists.end() && i < items->second.size(); ++i) {
                    for (const auto& p : scan.found) {
                        const auto v = items->second[i].find(p.name);
                        if (v == items->second[i].end()) {
                            // told once for the answer, however many of its items lack it
                            const std::string message = "the demo answer of " + service +
                                                        ": an item of " + name + " has no " +
                                                        p.name + " (the list's item says it)";
                            if (told.insert(std::to_string(a.at.line) + message).second) {
                                error(out, a.at, message);
                            }
                        } else if (!formatValue(p.format, v->second)) {
                            error(out, a.at,
                                  "the demo answer of " + service + ": " + p.name + " '" +
                                      v->second + "' " + refused(p.format));
                        }
                    }
                }
            }
        }
    }
}

}  // namespace rosto::dialogue::host_checks
