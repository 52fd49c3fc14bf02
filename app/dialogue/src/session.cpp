#include "rosto/dialogue/session.hpp"

#include <algorithm>
#include <chrono>
#include <thread>

namespace rosto::dialogue {

Session::Session(const Script& script, const Wording& wording, std::function<int()> localHour,
                 Host* host)
    : engine_(script, wording, std::move(localHour)),
      demoData_(host != nullptr ? nullptr
                                : std::make_unique<DataHost>(script, [this] { return now_; })),
      host_(host != nullptr ? host : demoData_.get()) {}

std::optional<HostAnswer> Session::waitForTheHost(const HostRequest& request) {
    using Clock = std::chrono::steady_clock;
    const auto started = Clock::now();
    const core::Seconds deadline = now_ + request.timeout;
    const core::Seconds before = now_;
    const std::unique_ptr<PendingCall> call = host_->start(request);
    for (;;) {
        if (std::optional<HostAnswer> answer = call->poll()) {
            return answer;
        }
        const std::optional<core::Seconds> due = call->due();
        const core::Seconds next = due ? *due : core::Seconds(before + (Clock::now() - started));
        if (next >= deadline) {
            call->cancel();
            now_ = deadline;
            return std::nullopt;
        }
        if (due) {
            now_ = std::max(now_, *due);  // the demo data's delay, on the session's own clock
        } else {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
            now_ = core::Seconds(before + (Clock::now() - started));
        }
    }
}

// `r`, and while a reply asks the host, its answer: the demo data's, or the host's (a host that
// does not answer in time is the engine's own timeout, as on the kiosk).
const Reply& Session::settle(Reply r) {
    steps_ = {r};
    for (int hop = 0; r.call && hop < 64; ++hop) {
        const std::optional<HostAnswer> answer = waitForTheHost(*r.call);
        const std::optional<Reply> next =
            answer ? engine_.answered(r.call->id, *answer, now_) : engine_.tick(now_);
        if (!next) {
            break;
        }
        r = *next;
        steps_.push_back(r);
    }
    last_ = r;
    return last_;
}

const Reply& Session::begin() {
    return settle(engine_.handle({Event::Kind::Arrive, ""}, now_));
}

std::optional<Reply> Session::act(const std::string& line) {
    now_ += core::Seconds(2);
    if (line == "timeout") {
        const auto due = engine_.nextDeadline();
        if (!due) {
            return std::nullopt;
        }
        now_ = std::max(now_, *due);
        const auto r = engine_.tick(now_);
        if (!r) {
            return r;
        }
        return settle(*r);
    }
    using Kind = Event::Kind;
    if (last_.screen == Reply::Screen::Handoff && !engine_.onWelcomeScreen() &&
        line != "cancelar" && line != "repetir" && line != "stop" && line != "timeout" &&
        line != "voltar") {
        if (line != "0") {
            return std::nullopt;  // the person called is on the way: the screen stays
        }
        return settle(engine_.handle({Kind::Cancel, ""}, now_));  // Voltar ao início, key 0
    }
    const bool typing = last_.input && last_.input->kind != InputKind::YesNo;
    const Kind kind = line == "stop"                    ? Kind::BargeIn
                      : line == "repetir"               ? Kind::Repeat
                      : line == "cancelar"              ? Kind::Cancel
                      : line == "voltar"                ? Kind::Back
                      : engine_.onWelcomeScreen()       ? Kind::Arrive
                      : typing && last_.choices.empty() ? Kind::Input
                                                        : Kind::Key;
    const Reply r = engine_.handle({kind, line}, now_);
    if (kind == Kind::BargeIn) {
        steps_ = {r};
        return r;
    }
    return settle(r);
}

}  // namespace rosto::dialogue
