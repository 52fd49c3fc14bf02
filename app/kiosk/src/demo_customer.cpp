#include "demo_customer.hpp"

#include <algorithm>

#include "rosto/dialogue/input_kind.hpp"

namespace rosto::kiosk {

namespace {

// Steps from each node to the nearest end node.
std::map<std::string, int> stepsToAnEnd(const dialogue::Script& script) {
    std::map<std::string, int> steps;
    for (const auto& n : script.nodes) {
        steps[n.name] = n.end ? 0 : 1 << 20;
    }
    for (bool changed = true; changed;) {
        changed = false;
        for (const auto& n : script.nodes) {
            int best = steps[n.name];
            for (const auto& o : n.options) {
                best = std::min(best, steps[o.next] + 1);
            }
            if (!n.next.empty()) {
                best = std::min(best, steps[n.next] + 1);
            }
            changed = changed || best < steps[n.name];
            steps[n.name] = best;
        }
    }
    return steps;
}

}  // namespace

DemoCustomer::DemoCustomer(const dialogue::Script& script)
    : script_(script), stepsToAnEnd_(stepsToAnEnd(script)) {}

DemoAction DemoCustomer::next(const dialogue::Reply& reply, const dialogue::Engine& engine,
                              core::Seconds t) {
    if (t < nextAt_ || reply.screen == dialogue::Reply::Screen::Waiting) {
        return {};  // not yet; or the terminal's systems are asked: the customer waits
    }
    DemoAction a;
    if (!typing_.empty()) {  // one key at a time, as a hand types
        a.kind = DemoAction::Kind::Type;
        a.character = typing_.front();
        typing_.erase(typing_.begin());
        nextAt_ = t + kKeystroke;
        confirming_ = typing_.empty();
        return a;
    }
    if (confirming_) {
        confirming_ = false;
        a.kind = DemoAction::Kind::Confirm;
        nextAt_ = t + kPause;
        return a;
    }
    nextAt_ = t + kPause;
    if (engine.onWelcomeScreen()) {
        actions_ = 0;
        if (reply.screen == dialogue::Reply::Screen::Welcome) {
            a.kind = DemoAction::Kind::Arrive;
        }
        return a;
    }
    ++actions_;
    const dialogue::Node* node = script_.find(engine.currentNode());
    if (reply.screen == dialogue::Reply::Screen::Handoff) {
        a.kind = DemoAction::Kind::BackToStart;  // the attendant came and went
    } else if (reply.input && node != nullptr && node->ask && reply.choices.empty()) {
        typing_ = dialogue::demoAnswerOf(*node->ask);
        nextAt_ = t;
        return next(reply, engine, t);
    } else if (!reply.choices.empty()) {
        a.kind = DemoAction::Kind::Choose;
        a.choice = turn_++ % reply.choices.size();
        for (size_t tries = 0; !reply.choices[a.choice].available && tries < 8; ++tries) {
            a.choice = turn_++ % reply.choices.size();  // a greyed one cannot be chosen
        }
        if (actions_ > kActionsPerPass && node != nullptr) {  // seen enough: towards the end
            int best = 1 << 30;
            for (size_t c = 0; c < reply.choices.size(); ++c) {
                if (!reply.choices[c].available) {
                    continue;
                }
                int steps = reply.choices[c].key == "1" ? (1 << 21) : (1 << 22);  // a Sim
                for (const auto& option : node->options) {
                    if (option.key == reply.choices[c].key) {
                        steps = stepsToAnEnd_[option.next];
                    }
                }
                if (steps < best) {
                    best = steps;
                    a.choice = c;
                }
            }
        }
    }
    return a;
}

}  // namespace rosto::kiosk
