#include "rosto/dialogue/session.hpp"

#include <algorithm>

namespace rosto::dialogue {

Session::Session(const Script& script, const Wording& wording, std::function<int()> localHour)
    : engine_(script, wording, std::move(localHour)) {}

const Reply& Session::begin() {
    last_ = engine_.handle({Event::Kind::Arrive, ""}, now_);
    return last_;
}

std::optional<Reply> Session::act(const std::string& line) {
    now_ += 2;
    if (line == "timeout") {
        const auto due = engine_.nextDeadline();
        if (!due) {
            return std::nullopt;
        }
        now_ = std::max(now_, *due);
        const auto r = engine_.tick(now_);
        if (r) {
            last_ = *r;
        }
        return r;
    }
    using Kind = Event::Kind;
    const bool typing = last_.input && last_.input->kind != InputKind::YesNo;
    const Kind kind = line == "stop"                    ? Kind::BargeIn
                      : line == "repetir"               ? Kind::Repeat
                      : line == "cancelar"              ? Kind::Cancel
                      : engine_.onWelcomeScreen()       ? Kind::Arrive
                      : typing && last_.choices.empty() ? Kind::Input
                                                        : Kind::Key;
    const Reply r = engine_.handle({kind, line}, now_);
    if (kind != Kind::BargeIn) {
        last_ = r;
    }
    return r;
}

}  // namespace rosto::dialogue
