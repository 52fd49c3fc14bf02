// The reading of a node: its speech, options, question and timeouts, each value checked with
// its place in the script.

#include "rosto/dialogue/input_kind.hpp"
#include "script_reader.hpp"

namespace rosto::dialogue::yaml {

namespace {

Ask readAsk(Reader& r, const YAML::Node& n) {
    Ask ask;
    ask.at = r.at(n);
    bool haveSlot = false;
    bool haveKind = false;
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
                    {"dia", "day"},       {"data", "date"},   {"digitos", "digits"},
                    {"numero", "digits"}, {"codigo", "code"}, {"simnao", "yesno"},
                    {"sim_nao", "yesno"}};
                const auto meant = kPortuguese.find(core::text::lowerAscii(*t));
                r.error(r.at(value),
                        "kind: expected digits, cpf, date, day, yesno or code, found '" + *t + "'" +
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
            if (const auto v = r.number(value, key, 0, 1e15)) {
                (key == "min" ? ask.min : ask.max) = static_cast<long long>(*v);
            }
        } else if (key == "secret" || key == "confirm") {
            if (const auto v = r.boolean(value, key)) {
                (key == "secret" ? ask.secret : ask.confirm) = *v;
            }
        }
    }
    if (!haveSlot) {
        r.error(ask.at, "ask: needs a slot (the name the value is kept under)");
    }
    if (!haveKind) {
        r.error(ask.at, "ask: needs a kind (digits, cpf, date, day, yesno or code)");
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

// call: { service, send, receive, timeout_s, idempotent } (or wait: the same for a device)
Call readCall(Reader& r, const YAML::Node& n, Call::Kind kind) {
    Call call;
    call.kind = kind;
    call.at = r.at(n);
    call.timeout = core::Seconds(kind == Call::Kind::Wait ? 60 : 8);
    const std::string what = kind == Call::Kind::Wait ? "wait" : "call";
    for (const auto& [key, value] :
         r.entries(n, {"service", "send", "receive", "timeout_s", "idempotent"}, what)) {
        if (key == "service") {
            if (const auto t = r.text(value, "service"); t && r.name(value, *t, "service")) {
                call.service = *t;
            }
        } else if (key == "send" || key == "receive") {
            (key == "send" ? call.send : call.receive) = readNames(r, value, key);
        } else if (key == "timeout_s") {
            if (const auto v = r.number(value, key, 1, kMaxCallTimeoutS)) {
                call.timeout = core::Seconds(*v);
            }
        } else if (const auto v = r.boolean(value, key)) {
            call.idempotent = *v;
        }
    }
    if (call.service.empty()) {
        r.error(call.at, what + ": needs a service (the name the host knows it by)");
    }
    return call;
}

// on: { outcome: node, … }
void readOutcomes(Reader& r, const YAML::Node& n, Node& node) {
    for (const auto& [outcome, value] : r.entries(n, {}, "on", true)) {
        if (const auto t = r.text(value, outcome); t && r.name(value, outcome, "on: outcome")) {
            node.on[outcome] = *t;
            node.onAt[outcome] = r.at(value);
        }
    }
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
    for (const auto& [key, value] :
         r.entries(n,
                   {"say", "options", "ask", "noinput", "nomatch", "next", "fail", "handoff", "end",
                    "barge_in", "timeouts", "call", "wait", "on", "wait_say", "taken"},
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
        }
    }
    node.meantKeys = r.meant;
    return node;
}

}  // namespace rosto::dialogue::yaml
