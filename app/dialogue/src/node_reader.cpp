// The reading of a node: its speech, options, question and timeouts, each value checked with
// its place in the script.

#include "rosto/dialogue/format.hpp"
#include "rosto/dialogue/input_kind.hpp"
#include "script_reader.hpp"

namespace rosto::dialogue::yaml {

namespace {

Ask readAsk(Reader& r, const YAML::Node& n) {
    Ask ask;
    ask.at = r.at(n);
    bool haveSlot = false;
    bool haveKind = false;
    // kept until the kind is known (YAML::Node's = assigns content, so optional's emplace)
    std::optional<YAML::Node> minNode, maxNode;
    for (const auto& [key, value] :
         r.entries(n, {"slot", "kind", "length", "min", "max", "secret", "confirm"}, "ask")) {
        if (key == "slot") {
            if (const auto t = r.text(value, "slot"); t && r.name(value, *t, "slot")) {
                ask.slot = *t;
                haveSlot = true;
            }
        } else if (key == "kind") {
            haveKind = true;  // a wrong one is reported once, below, not also as missing
            const auto t = r.text(value, "kind");
            const auto kind = t ? inputKindNamed(*t) : std::nullopt;
            if (t && !kind) {
                // the Portuguese words an author may write for them
                static const std::map<std::string, std::string> kPortuguese = {
                    {"dia", "day"},       {"data", "date"},      {"digitos", "digits"},
                    {"numero", "digits"}, {"codigo", "code"},    {"simnao", "yesno"},
                    {"sim_nao", "yesno"}, {"dinheiro", "money"}, {"valor", "money"}};
                const auto meant = kPortuguese.find(core::text::lowerAscii(*t));
                r.error(r.at(value),
                        "kind: expected digits, cpf, date, day, yesno, code or money, found '" +
                            *t + "'" +
                            (meant != kPortuguese.end() ? " — did you mean " + meant->second + "?"
                                                        : ""));
                ask.kindKnown = false;
            }
            if (kind) {
                ask.kind = *kind;
            }
        } else if (key == "length") {
            if (const auto v = r.number(value, "length", 1, 32)) {
                ask.length = static_cast<int>(*v);
            }
        } else if (key == "min" || key == "max") {
            (key == "min" ? minNode : maxNode).emplace(value);
        } else if (key == "secret" || key == "confirm") {
            if (const auto v = r.boolean(value, key)) {
                (key == "secret" ? ask.secret : ask.confirm) = *v;
            }
        }
    }
    for (const auto& [key, given] : {std::pair{"min", &minNode}, std::pair{"max", &maxNode}}) {
        if (!*given) {
            continue;
        }
        const YAML::Node& value = **given;
        std::optional<long long>& bound = std::string(key) == "min" ? ask.min : ask.max;
        if (ask.kind == InputKind::Money) {  // in reais, with cents: min: "4,40"
            const auto t = r.text(value, key);
            const auto centavos = t ? centavosOf(*t) : std::nullopt;
            if (t && !centavos) {
                r.error(r.at(value),
                        std::string(key) +
                            ": expected an amount in reais, e.g. \"4,40\" or \"200\", found '" +
                            *t + "'");
            }
            bound = centavos;
        } else if (const auto v = r.number(value, key, 0, 1e15)) {
            if (*v != static_cast<double>(static_cast<long long>(*v))) {
                r.error(
                    r.at(value),
                    std::string(key) +
                        ": expected a whole number (an amount in reais with cents is kind: money)");
            }
            bound = static_cast<long long>(*v);
        }
    }
    if (!haveSlot) {
        r.error(ask.at, "ask: needs a slot (the name the value is kept under)");
    }
    if (!haveKind) {
        r.error(ask.at, "ask: needs a kind (digits, cpf, date, day, yesno, code or money)");
    }
    if (ask.min && ask.max && *ask.min > *ask.max) {
        r.error(ask.at, "ask: min is larger than max");
    }
    if (ask.kind == InputKind::Code && ask.length == 0) {
        r.error(ask.at, "ask: a code needs its length (a booking code has 6)");
    }
    return ask;
}

// A list of slot or value names: [conta, agencia].
std::vector<std::string> readNames(Reader& r, const YAML::Node& n, const std::string& what) {
    std::vector<std::string> names;
    if (!n.IsSequence()) {
        r.error(r.at(n), what + ": expected a list of names, e.g. [conta]");
        return names;
    }
    for (const auto& item : n) {
        if (const auto t = r.text(item, what); t && r.name(item, *t, what)) {
            names.push_back(*t);
        }
    }
    return names;
}

// call: { service, send, receive, secret, timeout_s, idempotent, cancel } (or wait: the same
// for a device)
Call readCall(Reader& r, const YAML::Node& n, Call::Kind kind) {
    Call call;
    call.kind = kind;
    call.at = r.at(n);
    call.timeout = core::Seconds(kind == Call::Kind::Wait ? 60 : 8);
    const std::string what = kind == Call::Kind::Wait ? "wait" : "call";
    for (const auto& [key, value] :
         r.entries(n, {"service", "send", "receive", "secret", "timeout_s", "idempotent", "cancel"},
                   what)) {
        if (key == "service") {
            if (const auto t = r.text(value, "service"); t && r.name(value, *t, "service")) {
                call.service = *t;
            }
        } else if (key == "send" || key == "receive" || key == "secret") {
            (key == "send"      ? call.send
             : key == "receive" ? call.receive
                                : call.secret) = readNames(r, value, key);
        } else if (key == "timeout_s") {
            if (const auto v = r.number(value, key, 1, kMaxCallTimeoutS)) {
                call.timeout = core::Seconds(*v);
            }
        } else if (const auto v = r.boolean(value, key)) {
            (key == "cancel" ? call.cancellable : call.idempotent) = *v;
            if (key == "cancel") {
                call.cancelAt = r.at(value);
            }
        }
    }
    if (call.service.empty()) {
        r.error(call.at, what + ": needs a service (the name the host knows it by)");
    }
    return call;
}

// on: { outcome: node, … }, or for an outcome that brings values, outcome: { next, receive }
void readOutcomes(Reader& r, const YAML::Node& n, Node& node) {
    for (const auto& [outcome, value] : r.entries(n, {}, "on", true)) {
        if (!r.name(value, outcome, "on: outcome")) {
            continue;
        }
        if (!value.IsMap()) {
            if (const auto t = r.text(value, outcome)) {
                node.on[outcome] = *t;
                node.onAt[outcome] = r.at(value);
            }
            continue;
        }
        bool haveNext = false;
        for (const auto& [key, v] : r.entries(value, {"next", "receive"}, "on: " + outcome)) {
            if (key == "receive") {
                node.onReceive[outcome] = readNames(r, v, "receive");
            } else if (const auto t = r.text(v, "next")) {
                node.on[outcome] = *t;
                node.onAt[outcome] = r.at(v);
                haveNext = true;
            }
        }
        if (!haveNext) {
            r.error(r.at(value), "on: " + outcome + ": needs next (the node it leads to)");
        }
    }
}

// switch: { on: SLOT, cases: { value: NODE, … }, default: NODE }
Switch readSwitch(Reader& r, const YAML::Node& n) {
    Switch sw;
    sw.at = r.at(n);
    for (const auto& [key, value] : r.entries(n, {"on", "cases", "default"}, "switch")) {
        if (key == "on") {
            if (const auto t = r.text(value, "on"); t && r.name(value, *t, "switch: on")) {
                sw.slot = *t;
                sw.slotAt = r.at(value);
            }
        } else if (key == "cases") {
            for (const auto& [v, target] : r.entries(value, {}, "cases", true)) {
                if (const auto t = r.text(target, v)) {
                    sw.cases[v] = *t;
                    sw.caseAt[v] = r.at(target);
                }
            }
        } else if (const auto t = r.text(value, "default")) {
            sw.otherwise = *t;
            sw.otherwiseAt = r.at(value);
        }
    }
    if (sw.slot.empty()) {
        r.error(sw.at, "switch: needs on (the slot whose value it branches on)");
    }
    if (sw.cases.empty()) {
        r.error(sw.at, "switch: needs cases ({ value: NODE, … })");
    }
    if (sw.otherwise.empty()) {
        r.error(sw.at,
                "switch: needs default (where any other value goes: a host or a customer may "
                "bring one no case names)");
    }
    return sw;
}

Option readOption(Reader& r, const YAML::Node& n) {
    Option o;
    o.at = r.at(n);
    for (const auto& [key, value] : r.entries(n, {"key", "label", "next", "set"}, "option")) {
        if (key == "set") {
            for (const auto& [slot, v] : r.entries(value, {}, "set", true)) {
                if (const auto t = r.text(v, slot); t && r.name(v, slot, "set: slot")) {
                    o.set[slot] = *t;
                }
            }
            continue;
        }
        const auto t = r.text(value, key);
        if (!t) {
            continue;
        }
        if (key == "key") {
            o.key = *t;
            if (t->size() != 1 || (*t)[0] < '0' || (*t)[0] > '9') {
                r.error(r.at(value), "key: expected one keypad digit 0-9, found '" + *t + "'");
            }
        } else if (key == "label") {
            o.label = *t;
        } else {
            o.next = *t;
            o.nextAt = r.at(value);
        }
    }
    if (o.key.empty()) {
        r.error(o.at, "option: needs a key (the keypad digit)");
    }
    if (o.label.empty()) {
        r.error(o.at, "option: needs a label (the button text)");
    }
    if (o.next.empty()) {
        r.error(o.at, "option: needs next (the node it leads to)");
    }
    return o;
}

}  // namespace

Node readNode(Reader& r, const YAML::Node& nameKey, const YAML::Node& n, const Timeouts& defaults) {
    Node node;
    node.name = nameKey.Scalar();
    node.at = r.at(nameKey);  // where its name is written
    const std::string& name = node.name;
    r.meant.clear();
    for (const auto& [key, value] : r.entries(
             n,
             {"say", "options", "ask", "noinput", "nomatch", "next", "fail", "handoff", "end",
              "barge_in", "timeouts", "call", "wait", "on", "wait_say", "taken", "switch", "mood"},
             "node '" + name + "'")) {
        if (key == "say") {
            node.say = r.speech(value, "say");
        } else if (key == "noinput" || key == "nomatch") {
            (key == "noinput" ? node.noinput : node.nomatch) = r.speech(value, key);
        } else if (key == "options") {
            if (!value.IsSequence()) {
                r.error(r.at(value), "options: expected a list of { key, label, next }");
                continue;
            }
            for (const auto& item : value) {
                node.options.push_back(readOption(r, item));
            }
        } else if (key == "ask") {
            node.ask = readAsk(r, value);
        } else if (key == "next" || key == "fail") {
            if (const auto t = r.text(value, key)) {
                (key == "next" ? node.next : node.fail) = *t;
                (key == "next" ? node.nextAt : node.failAt) = r.at(value);
            }
        } else if (key == "handoff" || key == "end" || key == "barge_in") {
            if (const auto v = r.boolean(value, key)) {
                (key == "handoff" ? node.handoff : key == "end" ? node.end : node.bargeIn) = *v;
            }
        } else if (key == "timeouts") {
            node.timeouts = r.timeouts(value, defaults);
        } else if (key == "call" || key == "wait") {
            if (node.call) {
                r.error(r.at(value), "node '" + name + "': a node makes one call or one wait");
                continue;
            }
            node.call = readCall(r, value, key == "wait" ? Call::Kind::Wait : Call::Kind::Call);
        } else if (key == "on") {
            readOutcomes(r, value, node);
            node.onGiven = r.at(value);
        } else if (key == "wait_say") {
            node.waitSay = r.speech(value, "wait_say");
        } else if (key == "taken") {
            node.taken = readNames(r, value, key);
            node.takenAt = r.at(value);
        } else if (key == "switch") {
            node.branch = readSwitch(r, value);
        } else if (key == "mood") {
            if (const auto t = r.text(value, key)) {
                if (const auto mood = moodNamed(*t)) {
                    node.mood = *mood;
                } else {
                    r.error(r.at(value),
                            "mood: expected " + std::string(moodNames()) + ", found '" + *t + "'");
                }
            }
        }
    }
    node.meantKeys = r.meant;
    return node;
}

}  // namespace rosto::dialogue::yaml
