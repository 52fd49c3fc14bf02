// The checks a script passes before it runs, all of them, each problem with its position.

#include <algorithm>
#include <cstdio>
#include <deque>
#include <map>
#include <set>

#include "filled_slots.hpp"
#include "host_checks.hpp"
#include "rosto/core/text.hpp"
#include "rosto/core/utf8.hpp"
#include "rosto/dialogue/input_kind.hpp"
#include "rosto/dialogue/placeholders.hpp"
#include "rosto/dialogue/script.hpp"
#include "suggest.hpp"

namespace rosto::dialogue {

namespace {

using Slots = std::set<std::string>;

class Validator {
  public:
    explicit Validator(const Script& s) : s_(s) {}

    std::vector<Diagnostic> run() {
        for (const auto& n : s_.nodes) {
            byName_[n.name] = &n;
        }
        if (!s_.start.empty() && !byName_.count(s_.start)) {
            error(s_.startAt,
                  "start: no node named " + core::text::echoed(s_.start) + suggestion(s_.start));
        }
        checkTimeouts(s_.timeouts, {s_.file, 1, 1}, "timeouts");
        for (const auto& n : s_.nodes) {
            checkNode(n);
        }
        checkReachable();
        checkMessageLoops();
        checkPlaceholders();
        host_checks::checkLists(s_, out_);
        checkLook();
        return std::move(out_);
    }

  private:
    // Every text the kiosk writes on the brand's colours stands out 4.5:1, and the buttons 3:1
    // from the backdrop (WCAG 2.2 §1.4.3, §1.4.11).
    void checkLook() {
        const Look& l = s_.look;
        const auto check = [&](const std::optional<core::Rgb>& colour, const Position& at,
                               const char* key, core::Rgb against, double least,
                               const std::string& what) {
            if (!colour) {
                return;
            }
            const double ratio = core::contrastRatio(*colour, against);
            if (ratio < least) {
                char figures[64];
                std::snprintf(figures, sizeof figures, "%.1f:1; at least %.1f:1", ratio, least);
                error(at, std::string("look.") + key + ": " + what + " (" + core::hexOf(against) +
                              ") on " + core::hexOf(*colour) + " stand out only " + figures +
                              " is needed (WCAG 2.2)");
            }
        };
        check(l.primary, l.primaryAt, "primary", kTextOnPrimary, core::kTextContrast,
              "the buttons' labels and the header's name");
        check(l.accent, l.accentAt, "accent", kTextOnAccent, core::kTextContrast,
              "the options' keys and the word being spoken");
        check(l.background, l.backgroundAt, "background", kTextOnBackground, core::kTextContrast,
              "the notices");
        if (l.primary && l.background) {
            check(l.primary, l.primaryAt, "primary", *l.background, core::kEdgeContrast,
                  "the buttons against the backdrop");
        }
    }

    void error(const Position& at, const std::string& message) {
        out_.push_back({Diagnostic::Severity::Error, at, message});
    }
    void warning(const Position& at, const std::string& message) {
        out_.push_back({Diagnostic::Severity::Warning, at, message});
    }

    // The node a misspelled name most likely meant, "" when none is near.
    std::string nearestName(const std::string& name) const {
        std::string best;
        size_t bestDistance = std::min<size_t>(3, name.size() / 2 + 1);
        for (const auto& [candidate, _] : byName_) {
            const size_t d = editDistance(name, candidate);
            if (d < bestDistance) {
                bestDistance = d;
                best = candidate;
            }
        }
        return best;
    }
    std::string suggestion(const std::string& name) const {
        const std::string best = nearestName(name);
        return best.empty() ? "" : " — did you mean " + best + "?";
    }

    void checkReference(const std::string& target, const Position& at, const std::string& what) {
        if (!target.empty() && !byName_.count(target)) {
            error(at, what + ": no node named " + core::text::echoed(target) + suggestion(target));
            if (nearestName(target).empty() && !firstGuessless_) {
                firstGuessless_ = at;  // what it leads to is unknown: a cause to name
            }
        }
    }

    void checkTimeouts(const Timeouts& t, const Position& at, const std::string& what) {
        if (!(t.reprompt < t.moreTime && t.moreTime < t.reset)) {
            error(at, what + ": expected reprompt_s < more_time_s < reset_s");
        } else if (t.reset - t.moreTime < core::Seconds(20)) {
            error(at, what +
                          ": reset_s must come at least 20 s after more_time_s, so that the "
                          "customer can answer \"Precisa de mais tempo?\" (WCAG 2.2.1)");
        }
    }

    void checkNode(const Node& n) {
        const std::string where = "node '" + n.name + "'";
        if (n.say.empty()) {
            error(n.at, where + ": says nothing (give say: \"...\")");
        }
        for (size_t i = 0; i < n.say.alternatives.size(); ++i) {
            if (n.say.alternatives[i].find_first_not_of(" \t\n") == std::string::npos) {
                error(n.say.at[i], where + ": empty speech");
            }
        }
        for (const Speech* speech : {&n.say, &n.noinput, &n.nomatch}) {
            for (size_t i = 0; i < speech->alternatives.size(); ++i) {
                if (const size_t c = core::utf8::countCodePoints(speech->alternatives[i]);
                    c > kMaxSentenceCharacters) {
                    error(i < speech->at.size() ? speech->at[i] : n.at,
                          where + ": a sentence of " + std::to_string(c) +
                              " characters, more than " + std::to_string(kMaxSentenceCharacters) +
                              " (split it into nodes: a caption must fit the screen)");
                }
            }
        }
        if (!n.options.empty() && n.ask) {
            error(n.at, where + ": shows options and asks for input; a node does one of them");
        }
        if ((n.handoff || n.end) && (!n.options.empty() || n.ask || !n.next.empty())) {
            error(n.at, where + ": a " + (n.handoff ? "hand-off" : "end") +
                            " node ends the dialogue; it takes no options, ask or next");
        }
        if (n.handoff && n.end) {
            error(n.at, where + ": is both a hand-off and an end");
        }
        checkCall(n, where);
        const bool wayOutMisspelled =
            std::any_of(n.meantKeys.begin(), n.meantKeys.end(), [](const std::string& k) {
                return k == "next" || k == "options" || k == "handoff" || k == "end" ||
                       k == "call" || k == "wait";
            });
        if (wayOutMisspelled && !firstGuessless_) {
            firstGuessless_ = n.at;
        }
        checkSwitch(n, where);
        if (!n.handoff && !n.end && n.next.empty() && n.options.empty() && !n.branch &&
            !(n.call && n.on.count("ok")) && !wayOutMisspelled) {
            error(n.at, where + (n.ask ? ": asks for input but has no next (where it goes with "
                                         "the value)"
                                       : ": has no way out (give next, options, handoff: true "
                                         "or end: true)"));
        }
        checkReference(n.next, n.nextAt, "next");
        checkReference(n.fail, n.failAt, "fail");
        checkOptions(n, where);
        if (n.timeouts) {
            checkTimeouts(*n.timeouts, n.at, where + ": timeouts");
        }
        if (n.ask && n.ask->kind == InputKind::YesNo && n.ask->secret) {
            warning(n.ask->at, where + ": a yes/no answer is never secret");
        } else if (n.ask && n.ask->secret && shortestAnswerOf(*n.ask) < kMinSecretToHint) {
            warning(n.ask->at, where + ": a secret that can be shorter than " +
                                   std::to_string(kMinSecretToHint) +
                                   " characters: nothing of it is said or shown back, not even "
                                   "its last two (they would give too much of it away)");
        }
    }

    void checkSwitch(const Node& n, const std::string& where) {
        if (!n.branch) {
            return;
        }
        if (!n.options.empty() || n.ask || n.call || n.handoff || n.end || !n.next.empty()) {
            error(n.branch->at, where +
                                    ": a switch goes on by a value; the node takes no options, "
                                    "ask, call, next, handoff or end");
        }
        for (const auto& [value, target] : n.branch->cases) {
            checkReference(target, n.branch->caseAt.at(value), "switch: " + value);
        }
        checkReference(n.branch->otherwise, n.branch->otherwiseAt, "switch: default");
    }

    void checkOptions(const Node& n, const std::string& where) {
        if (n.options.size() > kMaxOptions) {
            error(n.options[kMaxOptions].at,
                  where + ": " + std::to_string(n.options.size()) + " options, more than the " +
                      std::to_string(kMaxOptions) + " keys beside the screen");
        }
        std::map<std::string, const Option*> keys;
        std::map<std::string, const Option*> labels;
        for (const auto& o : n.options) {
            checkReference(o.next, o.nextAt, "next");
            if (!o.key.empty() && !keys.emplace(o.key, &o).second) {
                error(o.at, where + ": key " + o.key + " is given to two options (first at line " +
                                std::to_string(keys[o.key]->at.line) + ")");
            }
            if (!o.label.empty() && !labels.emplace(o.label, &o).second) {
                error(o.at, where + ": two options are labelled '" + o.label + "'");
            }
            if (core::utf8::countCodePoints(o.label) > kMaxLabelCharacters) {
                warning(o.at, where + ": the label '" + o.label + "' has " +
                                  std::to_string(core::utf8::countCodePoints(o.label)) +
                                  " characters; more than " + std::to_string(kMaxLabelCharacters) +
                                  " do not fit a button in large type");
            }
        }
    }

    void checkCall(const Node& n, const std::string& where) {
        for (const auto& [outcome, target] : n.on) {
            checkReference(target, n.onAt.at(outcome), "on: " + outcome);
        }
        if (n.on.count("ok") && !n.next.empty()) {
            error(n.onAt.at("ok"), where +
                                       ": on: ok and next both say where an ok answer goes (next "
                                       "at line " +
                                       std::to_string(n.nextAt.line) + "); keep one");
        }
        host_checks::checkCall(s_, n, where, out_);
    }

    // Every node where a dialogue can go from `n`, with the slots the way there fills.
    std::vector<std::pair<const Node*, Slots>> successors(const Node& n) const {
        std::vector<std::pair<const Node*, Slots>> out;
        // a misspelled target counts as the node it most likely meant: the one error is
        // reported where it was made, not again as its consequences
        const auto add = [&](const std::string& target, Slots filled) {
            auto it = byName_.find(target);
            if (it == byName_.end() && !target.empty()) {
                it = byName_.find(nearestName(target));
            }
            if (it != byName_.end()) {
                out.emplace_back(it->second, std::move(filled));
            }
        };
        Slots received;
        if (n.call) {
            received.insert(n.call->receive.begin(), n.call->receive.end());
        }
        add(n.next, n.ask ? Slots{n.ask->slot} : received);
        for (const auto& [outcome, target] : n.on) {
            const auto brought = n.onReceive.find(outcome);
            add(target, outcome == kOutcomeOk ? received
                        : brought != n.onReceive.end()
                            ? Slots(brought->second.begin(), brought->second.end())
                            : Slots{});
        }
        for (const auto& o : n.options) {
            Slots set;
            for (const auto& [slot, _] : o.set) {
                set.insert(slot);
            }
            add(o.next, set);
        }
        if (n.branch) {
            for (const auto& [value, target] : n.branch->cases) {
                add(target, {});
            }
            add(n.branch->otherwise, {});
        }
        add(n.fail.empty() ? s_.start : n.fail, {});
        return out;
    }

    void checkReachable() {
        const auto start = byName_.find(s_.start);
        if (start == byName_.end()) {
            return;
        }
        std::set<const Node*> seen{start->second};
        std::deque<const Node*> queue{start->second};
        while (!queue.empty()) {
            const Node* n = queue.front();
            queue.pop_front();
            for (const auto& [next, _] : successors(*n)) {
                if (seen.insert(next).second) {
                    queue.push_back(next);
                }
            }
        }
        const std::string cause = firstGuessless_
                                      ? " (perhaps because of the error at " +
                                            std::to_string(firstGuessless_->line) + ":" +
                                            std::to_string(firstGuessless_->column) + ")"
                                      : "";
        for (const auto& n : s_.nodes) {
            if (!seen.count(&n)) {
                error(n.at, "node '" + n.name + "' cannot be reached from the start ('" + s_.start +
                                "')" + cause);
            }
        }
    }

    // Nodes that only speak and go on must not go round in a circle: the attendant would talk
    // for ever without waiting for the customer. Each such node has one way on, so one walk from
    // each node not yet seen finds every circle, each node walked once (a script of thousands of
    // nodes is checked in linear time). A circle is reported once, at its node written first.
    void checkMessageLoops() {
        const auto onward = [&](const Node* n) -> const Node* {
            if (!n->options.empty() || n->ask || n->next.empty()) {
                return nullptr;
            }
            const auto it = byName_.find(n->next);
            return it == byName_.end() ? nullptr : it->second;
        };
        enum class Seen { No, OnThisWalk, Done };
        std::map<const Node*, Seen> seen;
        std::map<const Node*, size_t> order;  // as written
        for (size_t i = 0; i < s_.nodes.size(); ++i) {
            order[&s_.nodes[i]] = i;
        }
        for (const auto& first : s_.nodes) {
            std::vector<const Node*> walk;
            for (const Node* n = &first; n != nullptr && seen[n] == Seen::No; n = onward(n)) {
                seen[n] = Seen::OnThisWalk;
                walk.push_back(n);
                const Node* next = onward(n);
                if (next != nullptr && seen[next] == Seen::OnThisWalk) {
                    std::vector<const Node*> circle(std::find(walk.begin(), walk.end(), next),
                                                    walk.end());
                    std::rotate(circle.begin(),
                                std::min_element(circle.begin(), circle.end(),
                                                 [&](const Node* a, const Node* b) {
                                                     return order[a] < order[b];
                                                 }),
                                circle.end());
                    std::string loop;
                    for (const Node* c : circle) {
                        loop += c->name + " → ";
                    }
                    error(circle.front()->at, "nodes " + loop + circle.front()->name +
                                                  " go round without waiting for the customer");
                    break;
                }
            }
            for (const Node* n : walk) {
                seen[n] = Seen::Done;
            }
        }
    }

    // The slots filled on every path into each node, for the slots the sentences name.
    FilledSlots filledOnEntry() const {
        std::set<std::string> named;
        for (const auto& n : s_.nodes) {
            if (n.branch) {
                named.insert(n.branch->slot);
            }
            for (const Speech* speech : {&n.say, &n.noinput, &n.nomatch}) {
                for (const auto& text : speech->alternatives) {
                    for (const auto& p : scanPlaceholders(text).found) {
                        named.insert(p.name);
                    }
                }
            }
        }
        std::vector<std::vector<FilledSlots::Way>> ways(s_.nodes.size());
        for (size_t i = 0; i < s_.nodes.size(); ++i) {
            for (auto& [target, filled] : successors(s_.nodes[i])) {
                ways[i].push_back({static_cast<size_t>(target - s_.nodes.data()),
                                   std::vector<std::string>(filled.begin(), filled.end())});
            }
        }
        const auto start = byName_.find(s_.start);
        return FilledSlots(ways,
                           start == byName_.end()
                               ? s_.nodes.size()
                               : static_cast<size_t>(start->second - s_.nodes.data()),
                           named);
    }

    void checkPlaceholders() {
        std::map<std::string, const Ask*> slotAsk;
        for (const auto& n : s_.nodes) {
            if (n.ask) {
                slotAsk.emplace(n.ask->slot, &*n.ask);
            }
        }
        for (const auto& n : s_.nodes) {
            for (const auto& o : n.options) {
                for (const auto& [slot, value] : o.set) {
                    chosen_[slot].push_back(value);
                }
            }
            if (n.call) {
                for (const auto& name : n.call->receive) {
                    received_[name].push_back(&*n.call);
                }
                for (const auto& [outcome, names] : n.onReceive) {
                    for (const auto& name : names) {
                        received_[name].push_back(&*n.call);
                    }
                }
            }
        }
        for (const auto& n : s_.nodes) {
            for (const auto& o : n.options) {
                for (const auto& [slot, value] : o.set) {
                    const auto ask = slotAsk.find(slot);
                    if (ask != slotAsk.end() && ask->second->kind == InputKind::Money &&
                        !centavosOf(value)) {
                        error(o.at, "node '" + n.name + "': the option sets '" + slot + "' to '" +
                                        value +
                                        "', which a money question asks: an amount in "
                                        "reais, e.g. \"20,00\"");
                    }
                }
            }
        }
        for (const auto& n : s_.nodes) {
            for (const auto& slot : n.taken) {
                if (!chosen_.count(slot)) {
                    error(n.takenAt, "node '" + n.name + "': taken: no option sets the slot '" +
                                         slot + "' (taken greys the options that set it)");
                }
            }
        }
        const auto filled = filledOnEntry();
        for (const auto& n : s_.nodes) {
            for (const Speech* speech : {&n.say, &n.noinput, &n.nomatch}) {
                for (size_t i = 0; i < speech->alternatives.size(); ++i) {
                    checkSentence(n, *speech, i, slotAsk, filled);
                }
            }
            if (n.branch) {
                checkSwitchValues(n, slotAsk, filled);
            }
        }
    }

    // The slot a switch branches on is there on every way in, and each case can be met: a value
    // an option sets, a yes/no's "sim"/"não", or one a call receives.
    void checkSwitchValues(const Node& n, const std::map<std::string, const Ask*>& slotAsk,
                           const FilledSlots& filledSlots) {
        const Switch& sw = *n.branch;
        const size_t node = static_cast<size_t>(&n - s_.nodes.data());
        const auto ask = slotAsk.find(sw.slot);
        const auto choice = chosen_.find(sw.slot);
        const bool received = received_.count(sw.slot) > 0;
        if (ask == slotAsk.end() && choice == chosen_.end() && !received &&
            !s_.data.count(sw.slot)) {
            error(sw.slotAt, "switch: no slot, no data value and no call's receive is named '" +
                                 sw.slot + "'");
            return;
        }
        if (!filledSlots.onEveryPathTo(node, sw.slot)) {
            error(sw.slotAt, "switch: the slot '" + sw.slot +
                                 "' is not filled on every path to node '" + n.name + "'");
        }
        if (received || ask != slotAsk.end()) {
            if (ask != slotAsk.end() && ask->second->kind == InputKind::YesNo) {
                for (const auto& [value, _] : sw.cases) {
                    if (value != "sim" && value != "não") {
                        warning(sw.caseAt.at(value), "switch: case '" + value +
                                                         "' is never met: a yes/no slot holds "
                                                         "\"sim\" or \"não\"");
                    }
                }
            }
            return;  // typed or a host's: any value may come (the default takes the rest)
        }
        for (const auto& [value, _] : sw.cases) {
            if (choice != chosen_.end() && std::find(choice->second.begin(), choice->second.end(),
                                                     value) == choice->second.end()) {
                warning(sw.caseAt.at(value), "switch: case '" + value +
                                                 "' is never met: no option sets '" + sw.slot +
                                                 "' to it");
            }
        }
    }

    // Alternative `i` of `speech`: each placeholder's problem where the placeholder is written.
    void checkSentence(const Node& n, const Speech& speech, size_t i,
                       const std::map<std::string, const Ask*>& slotAsk,
                       const FilledSlots& filledSlots) {
        const size_t node = static_cast<size_t>(&n - s_.nodes.data());
        const auto filled = [&](const std::string& slot) {
            return filledSlots.onEveryPathTo(node, slot);
        };
        const std::string& text = speech.alternatives[i];
        const PlaceholderScan scan = scanPlaceholders(text);
        if (scan.problem) {
            error(speech.at[i], "node '" + n.name + "': " + *scan.problem);
            return;
        }
        for (const auto& p : scan.found) {
            const std::string written = text.substr(p.offset, p.length);
            const Position at = speech.placeOf(i, p.offset);
            if (p.name == kGreetingPlaceholder) {
                if (p.format != Format::Plain) {
                    error(at, written + ": the greeting takes no format");
                }
                continue;
            }
            if (p.format == Format::List) {
                if (!s_.lists.count(p.name)) {
                    error(at, written + ": the script's lists: has no '" + p.name +
                                  "' (how one item is said: lists: { " + p.name +
                                  ": { item: \"…\" } })");
                } else if (!received_.count(p.name)) {
                    error(at, written + ": no call receives a list '" + p.name + "'");
                } else if (!filled(p.name)) {
                    error(at, written + ": the list '" + p.name +
                                  "' is not received on every path to node '" + n.name + "'");
                }
                continue;
            }
            if (const auto value = s_.data.find(p.name); value != s_.data.end()) {
                if (!formatValue(p.format, value->second)) {
                    error(at, written + ": the data value '" + value->second +
                                  "' cannot be written as " + formatName(p.format) + " (" + p.name +
                                  " in " + s_.dataFile + "; accepted: " + acceptedForms(p.format) +
                                  ")");
                }
                continue;
            }
            const auto ask = slotAsk.find(p.name);
            const auto choice = chosen_.find(p.name);
            const auto received = received_.find(p.name);
            if (ask == slotAsk.end() && choice == chosen_.end() && received == received_.end()) {
                error(at, written + ": no slot, no data value and no call's receive is named '" +
                              p.name + "'");
                continue;
            }
            if (received != received_.end()) {
                host_checks::checkReceived(s_, p, written, at, received->second, toldValues_, out_);
            }
            if (!filled(p.name)) {
                error(at, written + ": the slot '" + p.name +
                              "' is not filled on every path to node '" + n.name + "'");
            }
            if (choice != chosen_.end()) {
                for (const auto& value : choice->second) {
                    if (!formatValue(p.format, value)) {
                        error(at, written + ": an option sets '" + p.name + "' to '" + value +
                                      "', which cannot be written as " + formatName(p.format));
                    }
                }
            }
            if (ask != slotAsk.end() && ask->second->kindKnown &&
                !formatFits(p.format, ask->second->kind)) {
                error(at, written + ": the slot '" + p.name + "' holds " +
                              nameOf(ask->second->kind) + " input, which cannot be written as " +
                              formatName(p.format));
            }
        }
    }

    const Script& s_;
    std::map<std::string, const Node*> byName_;
    std::map<std::string, std::vector<const Call*>> received_;  // calls that receive a name
    std::optional<Position> firstGuessless_;  // a broken way whose target cannot be guessed
    std::map<std::string, std::vector<std::string>> chosen_;  // values options set, by slot
    std::set<std::string> toldValues_;                        // bad demo values already reported
    std::vector<Diagnostic> out_;
};

}  // namespace

std::vector<Diagnostic> validate(const Script& script) {
    return Validator(script).run();
}

}  // namespace rosto::dialogue
