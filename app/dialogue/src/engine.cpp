#include "rosto/dialogue/engine.hpp"

#include <algorithm>

#include "input.hpp"
#include "rosto/core/text.hpp"
#include "rosto/dialogue/format.hpp"
#include "rosto/dialogue/placeholders.hpp"

namespace rosto::dialogue {

namespace {

// Message nodes lead on by themselves; a validated script has no circle of them, and this bounds
// an unvalidated one.
constexpr int kMaxHops = 32;

std::string spaced(const std::string& s) {
    std::string out;
    for (const char c : s) {
        out += out.empty() ? "" : " ";
        out += c;
    }
    return out;
}

// The piece where `spoken` (at `sayOffset`) and `shown` (at `captionOffset`) differ, the words
// they share at either end left out ("com final 5 6" and "com final •••56": "5 6" and "•••56").
TextPiece differing(size_t sayOffset, const std::string& spoken, size_t captionOffset,
                    const std::string& shown) {
    size_t head = 0;  // bytes of whole words, each with its space, the same in both
    for (size_t i = 0; i < spoken.size() && i < shown.size() && spoken[i] == shown[i]; ++i) {
        if (spoken[i] == ' ') {
            head = i + 1;
        }
    }
    size_t tail = 0;
    for (size_t i = 1; i <= spoken.size() - head && i <= shown.size() - head &&
                       spoken[spoken.size() - i] == shown[shown.size() - i];
         ++i) {
        if (spoken[spoken.size() - i] == ' ') {
            tail = i;
        }
    }
    return {sayOffset + head, spoken.size() - head - tail, captionOffset + head,
            shown.size() - head - tail};
}

// A value as its placeholder writes it; as it is when it does not fit (a host's odd value).
std::string written(const Placeholder& p, const std::string& value) {
    if (p.format == Format::Count) {
        return countOf(value, p.argument).value_or(value);
    }
    return formatValue(p.format, value).value_or(value);
}

// The last two characters of a secret value, said "com final 4 5", shown "•••45"; nothing of a
// value shorter than kMinSecretToHint, where two characters would give too much of it away.
std::string lastTwo(const std::string& value) {
    return value.size() < kMinSecretToHint ? std::string() : value.substr(value.size() - 2);
}

}  // namespace

Engine::Engine(const Script& script, const Wording& wording, std::function<int()> localHour)
    : script_(script), wording_(wording), localHour_(std::move(localHour)), last_(welcome()) {
    for (const auto& n : script_.nodes) {
        if (n.ask && n.ask->secret) {
            secretSlots_.insert(n.ask->slot);
        }
        if (n.ask) {
            typedSlots_.insert(n.ask->slot);
            if (n.ask->kind == InputKind::Money) {
                moneySlots_.insert(n.ask->slot);
            }
        }
        if (n.call) {  // a card number the host reads back is masked as a typed PIN is
            secretSlots_.insert(n.call->secret.begin(), n.call->secret.end());
        }
        for (const Speech* speech : {&n.say, &n.noinput, &n.nomatch, &n.waitSay}) {
            for (const auto& text : speech->alternatives) {
                for (const auto& p : scanPlaceholders(text).found) {
                    formatsOf_[p.name].insert(p.format);
                }
            }
        }
    }
    for (const auto& [name, list] : script_.lists) {
        for (const auto& p : scanPlaceholders(list.item).found) {
            fieldFormatsOf_[name + "." + p.name].insert(p.format);
        }
    }
}

bool Engine::atSecretQuestion() const {
    return phase_ != Phase::Welcome && current().ask && current().ask->secret;
}

const Node& Engine::current() const {
    const Node* n = script_.find(node_);
    return n != nullptr ? *n : script_.nodes.front();
}

Engine::Rendered Engine::render(const std::string& text) const {
    const PlaceholderScan scan = scanPlaceholders(text);
    Rendered out;
    std::string& say = out.say;
    std::string& caption = out.caption;
    size_t from = 0;
    for (const auto& p : scan.found) {
        say += text.substr(from, p.offset - from);
        caption += text.substr(from, p.offset - from);
        from = p.offset + p.length;
        std::string spoken = text.substr(p.offset, p.length);  // left as written if unknown
        std::string shown = spoken;
        if (p.name == kGreetingPlaceholder) {
            spoken = shown = greetingAt(localHour_ ? localHour_() : 9);
        } else if (const auto list = lists_.find(p.name); list != lists_.end()) {
            if (p.format == Format::Count) {
                spoken = shown =
                    countOf(std::to_string(list->second.size()), p.argument).value_or(spoken);
            } else {
                std::tie(spoken, shown) = listSaidAndShown(p.name);
            }
            out.personal = true;
        } else if (const auto slot = slots_.find(p.name); slot != slots_.end()) {
            std::string value = fromSecret(slot->second);
            if (secretSlots_.count(p.name)) {
                spoken = secretSpoken(value);
                shown = secretShown(value);
            } else {
                spoken = shown = written(p, value);
            }
            wipe(value);
            out.personal = true;
        } else if (const auto data = script_.data.find(p.name); data != script_.data.end()) {
            spoken = shown = written(p, data->second);
        }
        if (spoken != shown) {
            out.pieces.push_back(differing(say.size(), spoken, caption.size(), shown));
        }
        say += spoken;
        caption += shown;
    }
    say += text.substr(from);
    caption += text.substr(from);
    return out;
}

void Engine::Rendered::append(const Rendered& next) {
    const size_t saySpace = say.empty() || next.say.empty() ? 0 : 1;
    const size_t captionSpace = caption.empty() || next.caption.empty() ? 0 : 1;
    for (TextPiece p : next.pieces) {
        p.sayOffset += say.size() + saySpace;
        p.captionOffset += caption.size() + captionSpace;
        pieces.push_back(p);
    }
    say += (saySpace ? " " : "") + next.say;
    caption += (captionSpace ? " " : "") + next.caption;
    personal = personal || next.personal;
}

// A secret value said back by its last two digits, or not at all when it is shorter than
// kMinSecretToHint, where two characters would give too much of it away.
std::string Engine::secretSpoken(const std::string& value) const {
    return value.size() < kMinSecretToHint ? wording_.undisclosed
                                           : wording_.endingIn + " " + spaced(lastTwo(value));
}

std::string Engine::secretShown(const std::string& value) const {
    return value.size() < kMinSecretToHint ? "•••" : wording_.endingIn + " •••" + lastTwo(value);
}

std::vector<Choice> Engine::yesNoChoices() const {
    return {{"1", wording_.yes}, {"2", wording_.no}};
}

Reply Engine::welcome() const {
    Reply r;
    r.screen = Reply::Screen::Welcome;
    r.say = r.caption = wording_.invitation;
    return r;
}

std::string Engine::nextAlternative(const Node& node, const Speech& speech,
                                    const std::string& which) {
    if (speech.empty()) {
        return {};
    }
    size_t& turn = turns_[node.name + "/" + which];
    return speech.alternatives[turn++ % speech.alternatives.size()];
}

bool Engine::isTaken(const Option& o) const {
    for (const auto& [slot, value] : o.set) {
        if (const auto t = taken_.find(slot); t != taken_.end() && t->second.count(value)) {
            return true;
        }
    }
    return false;
}

Reply Engine::preview(const Node& node) const {
    return present(node, node.say.empty() ? std::string() : node.say.alternatives.front(), {});
}

Reply Engine::present(const Node& node, const std::string& text, const Rendered& prefix) const {
    Reply r;
    r.node = node.name;
    Rendered rendered = prefix;
    rendered.append(render(text));
    if (node.call && !node.call->cancellable) {  // why Cancelar is greyed, said and shown
        rendered.append(render(wording_.callNoCancel));
    }
    r.say = std::move(rendered.say);
    r.caption = std::move(rendered.caption);
    r.pieces = std::move(rendered.pieces);
    r.personal = rendered.personal;
    r.bargeIn = node.bargeIn;
    if (node.call) {
        r.screen = Reply::Screen::Waiting;
        r.cancellable = node.call->cancellable;
    } else if (node.handoff) {
        r.screen = Reply::Screen::Handoff;
    } else if (node.end) {
        r.screen = Reply::Screen::Message;
    } else if (node.ask) {
        r.screen = Reply::Screen::Input;
        r.input = InputRequest{node.ask->kind, node.ask->length, node.ask->secret, node.ask->min,
                               node.ask->max};
        if (node.ask->kind == InputKind::YesNo) {
            r.choices = yesNoChoices();
        } else if (answeredByButtons(*node.ask)) {
            for (long long v = *node.ask->min; v <= *node.ask->max; ++v) {
                r.choices.push_back({std::to_string(v), std::to_string(v)});
            }
        }
    } else {
        r.screen = Reply::Screen::Menu;
        for (const auto& o : node.options) {
            r.choices.push_back({o.key, o.label, !isTaken(o)});
        }
    }
    r.wayBack = !r.choices.empty() && r.choices.size() < kMaxOptions && node.name != script_.start;
    r.previous = r.wayBack && asked_.size() >= 2 && asked_.back() == node.name;
    return r;
}

Reply Engine::enter(std::string name, core::Seconds now) {
    Rendered prefix;
    std::vector<std::string> entered;
    for (int hop = 0;; ++hop) {
        const Node* n = script_.find(name);
        if (n == nullptr) {
            return reset(now, "");  // a validated script never gets here
        }
        node_ = n->name;
        entered.push_back(n->name);
        for (const auto& slot : n->taken) {
            if (const auto v = slots_.find(slot); v != slots_.end()) {
                taken_[slot].insert(fromSecret(v->second));
            }
        }
        noinputCount_ = 0;
        nomatchCount_ = 0;
        typing_ = false;
        restartTimers(now);
        const std::string text = nextAlternative(*n, n->say, "say");
        if (n->branch && hop < kMaxHops) {  // say it and go on by the value
            prefix.append(render(text));
            const auto slot = slots_.find(n->branch->slot);
            std::string value = slot != slots_.end() ? fromSecret(slot->second) : std::string();
            const auto chosen = n->branch->cases.find(value);
            wipe(value);
            name = chosen != n->branch->cases.end() ? chosen->second : n->branch->otherwise;
            continue;
        }
        const bool message = n->options.empty() && !n->ask && !n->handoff && !n->end && !n->call;
        if (message && !n->next.empty() && hop < kMaxHops) {
            // Say it and go on: its words come first in the next node's speech.
            prefix.append(render(text));
            name = n->next;
            continue;
        }
        if (n->call) {
            asked_.clear();
        } else if ((n->ask || !n->options.empty()) &&
                   (asked_.empty() || asked_.back() != n->name)) {
            asked_.push_back(n->name);
        }
        Reply r = present(*n, text, prefix);
        r.entered = std::move(entered);
        if (n->call) {
            r.call = requestFor(*n);
            last_ = r;
            return r;
        }
        // The end of a session (a goodbye, or the hand-off to a person) forgets the customer
        // once the reply is made: what it says back was the last use of the slots.
        if (n->end || n->handoff) {
            forget();
            r.slotsCleared = true;
        }
        phase_ = n->end ? Phase::Welcome : n->handoff ? Phase::Handoff : Phase::Waiting;
        // Repetir after a goodbye (on the welcome screen) says the invitation, never the last
        // customer's words; at a hand-off it says the hand-off again.
        last_ = n->end ? welcome() : r;
        return r;
    }
}

// The customer forgotten, every way a session ends: their slots, the lists the host gave for
// them and the value being confirmed (the pool wipes what it is given back; `pending_` keeps
// its block, wiped in place).
void Engine::forget() {
    asked_.clear();
    taken_.clear();
    slots_.clear();
    lists_.clear();
    wipe(pending_);
}

Reply Engine::reset(core::Seconds now, const std::string& farewell) {
    (void)now;
    forget();
    phase_ = Phase::Welcome;
    node_.clear();
    Reply r;
    r.screen = Reply::Screen::Welcome;
    r.say = farewell;
    r.caption = farewell;
    r.slotsCleared = true;
    last_ = welcome();
    return r;
}

Reply Engine::reprompt(const Speech& escalation, int& count, core::Seconds now, bool silence) {
    const Node& n = current();
    ++count;
    lastPrompt_ = now;
    if (phase_ == Phase::Confirming) {
        Reply r = confirmQuestion(n);
        r.said = Reply::Said::Again;
        return r;
    }
    const bool exhausted =
        !escalation.empty() && count > static_cast<int>(escalation.alternatives.size());
    if (exhausted && silence) {
        return askMoreTime(now);  // a slow reader, or nobody there: never staff called for it
    }
    if (exhausted) {
        if (n.fail.empty()) {
            forget();
            Reply r = enter(script_.start, now);
            r.slotsCleared = true;
            last_ = r;
            return r;
        }
        return enter(n.fail, now);
    }
    const std::string text = escalation.empty()
                                 ? nextAlternative(n, n.say, "say")
                                 : escalation.alternatives[static_cast<size_t>(count - 1)];
    Reply r = present(n, text, {});
    r.said = Reply::Said::Again;
    last_ = r;
    return r;
}

Reply Engine::confirmQuestion(const Node& node) {
    const Ask& ask = *node.ask;
    std::string value = fromSecret(pending_);
    std::string spoken;
    std::string shown;
    if (ask.secret) {
        spoken = wording_.aNumber + " " + secretSpoken(value);
        shown = wording_.aNumber + " " + secretShown(value);
    } else {
        using ReadBack = InputKindRow::ReadBack;
        switch (rowOf(ask.kind).readBack) {
            case ReadBack::ByMask:  // "123.456.789-09": the value in the entry's places
                spoken = inMask(rowOf(ask.kind).mask, value);
                break;
            case ReadBack::AsDate:
                spoken = formatValue(Format::Date, value).value_or(value);
                break;
            case ReadBack::OneByOne:
                spoken = spaced(value);
                break;
            case ReadBack::AsDay:
                spoken = wording_.day + " " + value;
                break;
            case ReadBack::AsIs:
                spoken = value;
                break;
            case ReadBack::AsMoney:  // "R$ 30,00", said "trinta reais"
                spoken = formatValue(Format::Money, value).value_or(value);
                break;
        }
        shown = spoken;
    }
    wipe(value);
    Reply r;
    r.node = node.name;
    r.screen = Reply::Screen::Menu;
    r.say = wording_.readBackOf(spoken);
    r.caption = wording_.readBackOf(shown);
    if (spoken != shown) {
        const size_t at = wording_.readBack.find("{valor}");
        r.pieces.push_back(differing(at, spoken, at, shown));
    }
    r.choices = yesNoChoices();
    r.bargeIn = node.bargeIn;
    r.personal = true;
    last_ = r;
    return r;
}

Reply Engine::accept(const Node& node, const std::string& value, core::Seconds now) {
    if (node.ask->confirm) {
        pending_.assign(value.data(), value.size());  // in its pool block
        phase_ = Phase::Confirming;
        return confirmQuestion(node);
    }
    slots_[node.ask->slot] = toSecret(value);
    return enter(node.next, now);
}

// A customer at the welcome screen: Repetir says the invitation again, a touch on the goodbye
// brings the welcome screen at once, anything else starts a session.
Reply Engine::atWelcome(const Event& event, core::Seconds now) {
    if (event.kind == Event::Kind::Repeat) {
        return last_;
    }
    if (event.kind == Event::Kind::BargeIn) {
        Reply r = welcome();
        r.say.clear();
        r.stopSpeech = true;
        return r;
    }
    forget();
    ++session_;
    return enter(script_.start, now);
}

Reply Engine::moreTimeAnswered(const Node& n, const std::string& value, core::Seconds now) {
    const auto yes = yesOrNo(value);
    if (!yes) {
        return last_;
    }
    if (!*yes) {
        return reset(now, wording_.goodbye);
    }
    phase_ = pending_.empty() ? Phase::Waiting : Phase::Confirming;
    if (phase_ == Phase::Confirming) {
        return confirmQuestion(n);
    }
    Reply r = present(n, nextAlternative(n, n.say, "say"), {});
    last_ = r;
    return r;
}

Reply Engine::confirmationAnswered(const Node& n, const std::string& value, core::Seconds now) {
    const auto yes = yesOrNo(value);
    if (!yes) {
        return confirmQuestion(n);
    }
    phase_ = Phase::Waiting;
    if (*yes) {
        slots_[n.ask->slot] = pending_;
        wipe(pending_);
        return enter(n.next, now);
    }
    wipe(pending_);
    Reply r = present(n, nextAlternative(n, n.say, "say"), {});
    last_ = r;
    return r;
}

// The node's own answer: its question's input, or one of its options by key or label.
Reply Engine::nodeAnswered(const Node& n, const std::string& value, core::Seconds now) {
    if (n.ask) {
        if (const auto parsed = parseInput(*n.ask, value)) {
            return accept(n, *parsed, now);
        }
        return reprompt(n.nomatch, nomatchCount_, now, false);
    }
    for (const auto& o : n.options) {
        if (isTaken(o)) {
            continue;  // greyed: as if it were not there
        }
        if (o.key == value || core::text::lowerAscii(o.label) == core::text::lowerAscii(value)) {
            for (const auto& [slot, chosen] : o.set) {
                slots_[slot] = toSecret(chosen);
            }
            return enter(o.next, now);
        }
    }
    return reprompt(n.nomatch, nomatchCount_, now, false);
}

Reply Engine::handle(const Event& event, core::Seconds now) {
    if (phase_ == Phase::Welcome) {
        return atWelcome(event, now);
    }
    if (phase_ == Phase::Calling) {
        return duringCall(event, now);
    }
    const Node& n = current();
    switch (event.kind) {
        case Event::Kind::Repeat: {
            restartTimers(now);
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
            forget();
            Reply r = enter(script_.start, now);
            r.slotsCleared = true;
            last_ = r;
            return r;
        }
        case Event::Kind::Back:
            if (phase_ != Phase::Waiting || !last_.previous) {
                return sameScreenSaying("");  // nothing to go back to: the screen stays, quiet
            }
            asked_.pop_back();
            {
                const std::string before = asked_.back();
                asked_.pop_back();  // entered again just below
                return enter(before, now);
            }
        case Event::Kind::Key:
        case Event::Kind::Input:
            break;
    }
    restartTimers(now);
    typing_ = false;
    switch (phase_) {
        case Phase::MoreTime:
            return moreTimeAnswered(n, event.value, now);
        case Phase::Confirming:
            return confirmationAnswered(n, event.value, now);
        case Phase::Handoff:
            return last_;
        case Phase::Waiting:
        case Phase::Welcome:
        case Phase::Calling:
            break;
    }
    return nodeAnswered(n, event.value, now);
}

}  // namespace rosto::dialogue
