// The reading of what a script says about its host: the demo data's answers per service (what
// the offline kiosk and `rosto demo-host` answer) and the script's list formats.

#include "script_reader.hpp"

namespace rosto::dialogue::yaml {

namespace {

// { name: value, … } with plain values, each bounded.
std::map<std::string, std::string> readValues(Reader& r, const YAML::Node& n,
                                              const std::string& what) {
    std::map<std::string, std::string> values;
    for (const auto& [name, value] : r.entries(n, {}, what, true)) {
        if (values.size() == kMaxHostValues) {
            r.error(r.at(value), what + ": more than " + std::to_string(kMaxHostValues) +
                                     " values in one answer");
            break;
        }
        const auto t = r.text(value, name);
        if (t && r.name(value, name, what + ": name")) {
            if (t->size() > kMaxValueCharacters) {
                r.error(r.at(value), name + ": a value of " + std::to_string(t->size()) +
                                         " bytes, more than " +
                                         std::to_string(kMaxValueCharacters));
                continue;
            }
            values[name] = *t;
        }
    }
    return values;
}

DemoAnswer readAnswer(Reader& r, const YAML::Node& n) {
    DemoAnswer a;
    a.at = r.at(n);
    for (const auto& [key, value] :
         r.entries(n, {"when", "outcome", "values", "lists", "delay_s"}, "answer")) {
        if (key == "when" || key == "values") {
            (key == "when" ? a.when : a.values) = readValues(r, value, key);
        } else if (key == "outcome") {
            if (const auto t = r.text(value, key); t && r.name(value, *t, "outcome")) {
                a.outcome = *t;
            }
        } else if (key == "delay_s") {
            if (const auto v = r.number(value, key, 0, 120)) {
                a.delay = core::Seconds(*v);
            }
        } else {
            for (const auto& [list, items] : r.entries(value, {}, "lists", true)) {
                if (!r.name(items, list, "lists: name")) {
                    continue;
                }
                if (!items.IsSequence() || items.size() > kMaxListItems) {
                    r.error(r.at(items), list + ": expected a list of at most " +
                                             std::to_string(kMaxListItems) +
                                             " items, each { field: value, … }");
                    continue;
                }
                auto& out = a.lists[list];
                for (const auto& item : items) {
                    out.push_back(readValues(r, item, list));
                }
            }
        }
    }
    return a;
}

}  // namespace

void readServices(Reader& r, const YAML::Node& n, Script& script) {
    for (const auto& [service, answers] : r.entries(n, {}, "services", true)) {
        if (!r.name(answers, service, "service")) {
            continue;
        }
        if (!answers.IsSequence() || answers.size() == 0) {
            r.error(r.at(answers), service +
                                       ": expected a list of answers, each { outcome, values, "
                                       "lists, when, delay_s }");
            continue;
        }
        auto& out = script.demoAnswers[service];
        for (const auto& answer : answers) {
            out.push_back(readAnswer(r, answer));
        }
    }
}

void readLists(Reader& r, const YAML::Node& n, Script& script) {
    for (const auto& [name, value] : r.entries(n, {}, "lists", true)) {
        if (!r.name(value, name, "list")) {
            continue;
        }
        ListFormat f;
        f.at = r.at(value);
        for (const auto& [key, v] :
             r.entries(value, {"item", "say_at_most", "join", "if_empty"}, "list " + name)) {
            if (key == "item") {
                if (const auto t = r.text(v, "item")) {
                    f.item = *t;
                    f.itemAt = r.at(v);
                }
            } else if (key == "join" || key == "if_empty") {
                if (const auto t = r.text(v, key)) {
                    (key == "join" ? f.join : f.ifEmpty) = *t;
                    if (key == "join" && (t->empty() || t->size() > 8)) {
                        r.error(r.at(v), "list " + name +
                                             ": join: expected a separator of 1 to 8 "
                                             "characters, e.g. \"; \"");
                    }
                }
            } else if (const auto count = r.number(v, key, 1, kMaxSpokenItems)) {
                f.sayAtMost = static_cast<size_t>(*count);
            }
        }
        if (f.item.empty()) {
            r.error(f.at, "list " + name +
                              ": needs item, how one item is said (e.g. \"{descricao}, "
                              "{valor:money}\")");
        }
        script.lists[name] = f;
    }
}

}  // namespace rosto::dialogue::yaml
