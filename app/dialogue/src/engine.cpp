#include "rosto/dialogue/engine.hpp"

#include <algorithm>

#include "rosto/core/text.hpp"
#include "rosto/dialogue/format.hpp"
#include "rosto/dialogue/placeholders.hpp"

namespace rosto::dialogue {

namespace {

// Message nodes lead on by themselves; a validated script has no circle of them, and this bounds
// an unvalidated one.
constexpr int kMaxHops = 32;

std::string onlyDigits(const std::string& s) {
    std::string d;
    for (const char c : s) {
        if (c >= '0' && c <= '9') {
            d += c;
        }
    }
    return d;
}

std::optional<bool> yesOrNo(const std::string& value) {
    const std::string v = core::text::lowerAscii(value);
    if (v == "1" || v == "sim" || v == "s") {
        return true;
    }
    if (v == "2" || v == "não" || v == "nao" || v == "n") {
        return false;
    }
    return std::nullopt;
}

// The value as kept in its slot, or nullopt when it does not fit the question.
std::optional<std::string> parseInput(const Ask& ask, const std::string& raw) {
    switch (ask.kind) {
        case InputKind::Digits: {
            if (!core::text::isDigits(raw) || raw.size() > 18 ||
                (ask.length > 0 && raw.size() != static_cast<size_t>(ask.length))) {
                return std::nullopt;
            }
            const long long v = std::stoll(raw);
            if ((ask.min && v < *ask.min) || (ask.max && v > *ask.max)) {
                return std::nullopt;
            }
            return raw;
        }
        case InputKind::Cpf:
            return isValidCpf(raw) ? std::optional(onlyDigits(raw)) : std::nullopt;
        case InputKind::Date: {
            const std::string d = onlyDigits(raw);
            if (d.size() != 8 || raw.size() > 10) {
                return std::nullopt;
            }
            const std::string iso = d.substr(4, 4) + "-" + d.substr(2, 2) + "-" + d.substr(0, 2);
            return formatValue(Format::Date, iso) ? std::optional(iso) : std::nullopt;
        }
        case InputKind::DayOfMonth: {
            if (!core::text::isDigits(raw) || raw.size() > 2 || std::stoi(raw) < 1 ||
                std::stoi(raw) > 31) {
                return std::nullopt;
            }
            return std::to_string(std::stoi(raw));
        }
        case InputKind::YesNo: {
            const auto yes = yesOrNo(raw);
            return yes ? std::optional<std::string>(*yes ? "sim" : "não") : std::nullopt;
        }
        case InputKind::Code: {
            std::string code;
            for (const char c : raw) {
                if ((c >= '0' && c <= '9') || (c >= 'A' && c <= 'Z')) {
                    code += c;
                } else if (c >= 'a' && c <= 'z') {
                    code += static_cast<char>(c - 'a' + 'A');
                } else {
                    return std::nullopt;
                }
            }
            return static_cast<int>(code.size()) == ask.length ? std::optional(code) : std::nullopt;
        }
    }
    return std::nullopt;
}

// The last two characters, spaced, for a secret value: said "terminado em 4 5", shown "•••45".
std::string lastTwo(const std::string& value) {
    return value.size() <= 2 ? value : value.substr(value.size() - 2);
}

std::string spaced(const std::string& s) {
    std::string out;
    for (const char c : s) {
        out += out.empty() ? "" : " ";
        out += c;
    }
    return out;
}

const std::vector<Choice>& yesNoChoices() {
    static const std::vector<Choice> c = {{"1", "Sim"}, {"2", "Não"}};
    return c;
}

}  // namespace

Engine::Engine(const Script& script, std::function<int()> localHour)
    : script_(script), localHour_(std::move(localHour)) {
    for (const auto& n : script_.nodes) {
        if (n.ask && n.ask->secret) {
            secretSlots_.insert(n.ask->slot);
        }
    }
}

const Node& Engine::current() const {
    const Node* n = script_.find(node_);
    return n != nullptr ? *n : script_.nodes.front();
}

void Engine::restartTimers(double nowS) {
    lastActionS_ = nowS;
    lastPromptS_ = nowS;
}

// Only the timers that this very reply started (set at its decision's time, the value the
// caller gave to handle() or tick()) move; a later action or prompt has timers of its own.
void Engine::promptHeard(double decidedS, double nowS) {
    if (lastPromptS_ == decidedS) {
        lastPromptS_ = std::max(lastPromptS_, nowS);
    }
    if (lastActionS_ == decidedS) {
        lastActionS_ = std::max(lastActionS_, nowS);
    }
}

std::pair<std::string, std::string> Engine::render(const std::string& text) const {
    const PlaceholderScan scan = scanPlaceholders(text);
    std::string say;
    std::string caption;
    size_t from = 0;
    for (const auto& p : scan.found) {
        say += text.substr(from, p.offset - from);
        caption += text.substr(from, p.offset - from);
        from = p.offset + p.length;
        std::string spoken = text.substr(p.offset, p.length);  // left as written if unknown
        std::string shown = spoken;
        if (p.name == kGreetingPlaceholder) {
            spoken = shown = greetingAt(localHour_ ? localHour_() : 9);
        } else if (const auto slot = slots_.find(p.name); slot != slots_.end()) {
            if (secretSlots_.count(p.name)) {
                spoken = "com final " + spaced(lastTwo(slot->second));
                shown = "com final •••" + lastTwo(slot->second);
            } else {
                spoken = shown = formatValue(p.format, slot->second).value_or(slot->second);
            }
        } else if (const auto data = script_.data.find(p.name); data != script_.data.end()) {
            spoken = shown = formatValue(p.format, data->second).value_or(data->second);
        }
        say += spoken;
        caption += shown;
    }
    say += text.substr(from);
    caption += text.substr(from);
    return {say, caption};
}

std::string Engine::nextAlternative(const Node& node, const Speech& speech,
                                    const std::string& which) {
    if (speech.empty()) {
        return {};
    }
    size_t& turn = turns_[node.name + "/" + which];
    return speech.alternatives[turn++ % speech.alternatives.size()];
}

Reply Engine::present(const Node& node, const std::string& text, std::string prefixCaption) {
    Reply r;
    r.node = node.name;
    const auto [say, caption] = render(text);
    r.say = say;
    r.caption = prefixCaption.empty() ? caption : prefixCaption + " " + caption;
    r.bargeIn = node.bargeIn;
    if (node.handoff) {
        r.screen = Reply::Screen::Handoff;
    } else if (node.end) {
        r.screen = Reply::Screen::Message;
    } else if (node.ask) {
        r.screen = Reply::Screen::Input;
        r.input = InputRequest{node.ask->kind, node.ask->length, node.ask->secret};
        if (node.ask->kind == InputKind::YesNo) {
            r.choices = yesNoChoices();
        }
    } else {
        r.screen = Reply::Screen::Menu;
        for (const auto& o : node.options) {
            r.choices.push_back({o.key, o.label});
        }
    }
    return r;
}

Reply Engine::enter(std::string name, double nowS, std::string prefix) {
    std::string prefixCaption;
    std::vector<std::string> entered;
    for (int hop = 0;; ++hop) {
        const Node* n = script_.find(name);
        if (n == nullptr) {
            return reset(nowS, "");  // a validated script never gets here
        }
        node_ = n->name;
        entered.push_back(n->name);
        noinputCount_ = 0;
        nomatchCount_ = 0;
        restartTimers(nowS);
        const std::string text = nextAlternative(*n, n->say, "say");
        const bool message = n->options.empty() && !n->ask && !n->handoff && !n->end;
        if (message && !n->next.empty() && hop < kMaxHops) {
            // Say it and go on: its words come first in the next node's speech.
            const auto [say, caption] = render(text);
            prefix += (prefix.empty() ? "" : " ") + say;
            prefixCaption += (prefixCaption.empty() ? "" : " ") + caption;
            name = n->next;
            continue;
        }
        Reply r = present(*n, text, prefixCaption);
        r.entered = std::move(entered);
        if (!prefix.empty()) {
            r.say = prefix + " " + r.say;
        }
        if (n->end) {
            slots_.clear();
            phase_ = Phase::Welcome;
            r.slotsCleared = true;
        } else {
            phase_ = n->handoff ? Phase::Handoff : Phase::Waiting;
        }
        last_ = r;
        return r;
    }
}

Reply Engine::reset(double nowS, const std::string& farewell) {
    (void)nowS;
    slots_.clear();
    pending_.clear();
    phase_ = Phase::Welcome;
    node_.clear();
    Reply r;
    r.screen = Reply::Screen::Welcome;
    r.say = farewell;
    r.caption = farewell;
    r.slotsCleared = true;
    last_ = r;
    return r;
}

Reply Engine::reprompt(const Speech& escalation, int& count, double nowS) {
    const Node& n = current();
    ++count;
    lastPromptS_ = nowS;
    if (phase_ == Phase::Confirming) {
        return confirmQuestion(n);
    }
    if (!escalation.empty() && count > static_cast<int>(escalation.alternatives.size())) {
        if (n.fail.empty()) {
            slots_.clear();
            Reply r = enter(script_.start, nowS);
            r.slotsCleared = true;
            last_ = r;
            return r;
        }
        return enter(n.fail, nowS);
    }
    const std::string text = escalation.empty()
                                 ? nextAlternative(n, n.say, "say")
                                 : escalation.alternatives[static_cast<size_t>(count - 1)];
    Reply r = present(n, text, "");
    last_ = r;
    return r;
}

Reply Engine::confirmQuestion(const Node& node) {
    const Ask& ask = *node.ask;
    std::string spoken;
    std::string shown;
    if (ask.secret) {
        spoken = "um número com final " + spaced(lastTwo(pending_));
        shown = "um número com final •••" + lastTwo(pending_);
    } else {
        switch (ask.kind) {
            case InputKind::Cpf:
                spoken = pending_.substr(0, 3) + "." + pending_.substr(3, 3) + "." +
                         pending_.substr(6, 3) + "-" + pending_.substr(9, 2);
                break;
            case InputKind::Date:
                spoken = formatValue(Format::Date, pending_).value_or(pending_);
                break;
            case InputKind::Digits:
            case InputKind::Code:
                spoken = spaced(pending_);
                break;
            case InputKind::DayOfMonth:
                spoken = "dia " + pending_;
                break;
            case InputKind::YesNo:
                spoken = pending_;
                break;
        }
        shown = spoken;
    }
    Reply r;
    r.node = node.name;
    r.screen = Reply::Screen::Menu;
    r.say = "Você digitou " + spoken + ". Está correto?";
    r.caption = "Você digitou " + shown + ". Está correto?";
    r.choices = yesNoChoices();
    r.bargeIn = node.bargeIn;
    last_ = r;
    return r;
}

Reply Engine::accept(const Node& node, const std::string& value, double nowS) {
    if (node.ask->confirm) {
        pending_ = value;
        phase_ = Phase::Confirming;
        return confirmQuestion(node);
    }
    slots_[node.ask->slot] = value;
    return enter(node.next, nowS);
}

Reply Engine::handle(const Event& event, double nowS) {
    if (phase_ == Phase::Welcome) {
        if (event.kind == Event::Kind::Repeat || event.kind == Event::Kind::BargeIn) {
            Reply r = last_;
            r.stopSpeech = event.kind == Event::Kind::BargeIn;
            return r;
        }
        slots_.clear();
        return enter(script_.start, nowS);
    }
    const Node& n = current();
    switch (event.kind) {
        case Event::Kind::Repeat: {
            restartTimers(nowS);
            return last_;
        }
        case Event::Kind::BargeIn:
        case Event::Kind::Arrive: {
            Reply r = last_;
            r.say.clear();
            r.stopSpeech = event.kind == Event::Kind::BargeIn && last_.bargeIn;
            return r;
        }
        case Event::Kind::Cancel: {
            slots_.clear();
            pending_.clear();
            Reply r = enter(script_.start, nowS);
            r.slotsCleared = true;
            last_ = r;
            return r;
        }
        case Event::Kind::Key:
        case Event::Kind::Input:
            break;
    }
    restartTimers(nowS);
    const std::string& value = event.value;
    switch (phase_) {
        case Phase::MoreTime: {
            const auto yes = yesOrNo(value);
            if (!yes) {
                return last_;
            }
            if (!*yes) {
                return reset(nowS, kGoodbye);
            }
            phase_ = pending_.empty() ? Phase::Waiting : Phase::Confirming;
            if (phase_ == Phase::Confirming) {
                return confirmQuestion(n);
            }
            Reply r = present(n, nextAlternative(n, n.say, "say"), "");
            last_ = r;
            return r;
        }
        case Phase::Confirming: {
            const auto yes = yesOrNo(value);
            if (!yes) {
                return confirmQuestion(n);
            }
            phase_ = Phase::Waiting;
            if (*yes) {
                slots_[n.ask->slot] = pending_;
                pending_.clear();
                return enter(n.next, nowS);
            }
            pending_.clear();
            Reply r = present(n, nextAlternative(n, n.say, "say"), "");
            last_ = r;
            return r;
        }
        case Phase::Handoff:
            return last_;
        case Phase::Waiting:
        case Phase::Welcome:
            break;
    }
    if (n.ask) {
        if (const auto parsed = parseInput(*n.ask, value)) {
            return accept(n, *parsed, nowS);
        }
        return reprompt(n.nomatch, nomatchCount_, nowS);
    }
    for (const auto& o : n.options) {
        if (o.key == value || core::text::lowerAscii(o.label) == core::text::lowerAscii(value)) {
            for (const auto& [slot, chosen] : o.set) {
                slots_[slot] = chosen;
            }
            return enter(o.next, nowS);
        }
    }
    return reprompt(n.nomatch, nomatchCount_, nowS);
}

std::optional<double> Engine::nextDeadline() const {
    if (phase_ == Phase::Welcome) {
        return std::nullopt;
    }
    const Timeouts& t = script_.timeoutsOf(current());
    const double reset = lastActionS_ + t.resetS;
    if (phase_ == Phase::MoreTime || phase_ == Phase::Handoff) {
        return reset;
    }
    return std::min({reset, lastActionS_ + t.moreTimeS, lastPromptS_ + t.repromptS});
}

std::optional<Reply> Engine::tick(double nowS) {
    const auto due = nextDeadline();
    if (!due || nowS < *due) {
        return std::nullopt;
    }
    const Timeouts& t = script_.timeoutsOf(current());
    if (nowS >= lastActionS_ + t.resetS) {
        return reset(nowS, "");
    }
    if (nowS >= lastActionS_ + t.moreTimeS) {
        phase_ = Phase::MoreTime;  // a pending confirmation is asked again after a Sim
        lastPromptS_ = nowS;
        Reply r;
        r.node = node_;
        r.screen = Reply::Screen::Menu;
        r.say = r.caption = kMoreTimeQuestion;
        r.choices = yesNoChoices();
        last_ = r;
        return r;
    }
    return reprompt(current().noinput, noinputCount_, nowS);
}

}  // namespace rosto::dialogue
