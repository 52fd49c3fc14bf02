// The reading of a node: its speech, options, question and timeouts, each value checked with
// its place in the script.

#include "script_reader.hpp"

namespace rosto::dialogue::yaml {

namespace {

std::optional<InputKind> inputKindNamed(const std::string& s) {
    static const std::map<std::string, InputKind> kinds = {
        {"digits", InputKind::Digits},  {"cpf", InputKind::Cpf},     {"date", InputKind::Date},
        {"day", InputKind::DayOfMonth}, {"yesno", InputKind::YesNo}, {"code", InputKind::Code}};
    const auto it = kinds.find(s);
    return it == kinds.end() ? std::nullopt : std::optional(it->second);
}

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
            const auto t = r.text(value, "kind");
            const auto kind = t ? inputKindNamed(*t) : std::nullopt;
            if (t && !kind) {
                r.error(r.at(value),
                        "kind: expected digits, cpf, date, day, yesno or code, found '" + *t + "'");
            }
            if (kind) {
                ask.kind = *kind;
                haveKind = true;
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
    for (const auto& [key, value] :
         r.entries(n,
                   {"say", "options", "ask", "noinput", "nomatch", "next", "fail", "handoff", "end",
                    "barge_in", "timeouts"},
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
        }
    }
    return node;
}

}  // namespace rosto::dialogue::yaml
