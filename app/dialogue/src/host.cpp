#include "rosto/dialogue/host.hpp"

#include <algorithm>

namespace rosto::dialogue {

HostAnswer hostError(std::string problem, const char* outcome) {
    HostAnswer a;
    a.outcome = outcome;
    a.problem = std::move(problem);
    return a;
}

bool isFailure(const std::string& outcome) {
    return outcome == kOutcomeError || outcome == kOutcomeTimeout ||
           outcome == kOutcomeUnreachable || outcome == kOutcomeInvalid;
}

const char* reasonName(CancelReason reason) {
    return reason == CancelReason::Customer ? "customer" : "timeout";
}

std::pair<HostAnswer, core::Seconds> DemoAnswers::answerFor(const std::string& service,
                                                            const SecretSlots& sent) {
    const auto found = script_.demoAnswers.find(service);
    if (found == script_.demoAnswers.end()) {
        return {hostUnreachable("the demo data has no answers for service '" + service + "'"),
                core::Seconds(0)};
    }
    std::vector<const DemoAnswer*> matching;
    for (const auto& a : found->second) {
        const bool matches = std::all_of(a.when.begin(), a.when.end(), [&](const auto& w) {
            const auto it = sent.find(w.first);
            return it != sent.end() && fromSecret(it->second) == w.second;
        });
        if (matches) {
            matching.push_back(&a);
        }
    }
    if (matching.empty()) {
        return {
            hostUnreachable("no demo answer of service '" + service + "' matches what was sent"),
            core::Seconds(0)};
    }
    // The answers of a `when` that matches come before the ones for any value: the first is
    // the most specific one written; those for any value are given in turn.
    const auto specific = std::find_if(matching.begin(), matching.end(),
                                       [](const DemoAnswer* a) { return !a->when.empty(); });
    const DemoAnswer& chosen =
        specific != matching.end() ? **specific : *matching[turns_[service]++ % matching.size()];
    HostAnswer answer;
    answer.outcome = chosen.outcome;
    for (const auto& [name, value] : chosen.values) {
        answer.values[name] = toSecret(value);
    }
    for (const auto& [name, items] : chosen.lists) {
        HostList& list = answer.lists[name];
        for (const auto& item : items) {
            SecretSlots fields;
            for (const auto& [field, value] : item) {
                fields[field] = toSecret(value);
            }
            list.push_back(std::move(fields));
        }
    }
    return {std::move(answer), chosen.delay};
}

namespace {

class DataCall : public PendingCall {
  public:
    DataCall(HostAnswer answer, core::Seconds due, core::Clock clock)
        : answer_(std::move(answer)), due_(due), clock_(std::move(clock)) {}
    std::optional<HostAnswer> poll() override {
        if (!answer_ || clock_() < due_) {
            return std::nullopt;
        }
        std::optional<HostAnswer> a = std::move(answer_);
        answer_.reset();
        return a;
    }
    void cancel() override { answer_.reset(); }
    std::optional<core::Seconds> due() const override {
        return answer_ ? std::optional(due_) : std::nullopt;
    }

  private:
    std::optional<HostAnswer> answer_;
    core::Seconds due_;
    core::Clock clock_;
};

}  // namespace

DataHost::DataHost(const Script& script, core::Clock clock)
    : answers_(script), clock_(std::move(clock)) {}

std::unique_ptr<PendingCall> DataHost::start(const HostRequest& request) {
    auto [answer, delay] = answers_.answerFor(request.service, request.sent);
    return std::make_unique<DataCall>(std::move(answer), clock_() + delay, clock_);
}

std::unique_ptr<PendingCall> DataHost::cancel(const HostRequest&, CancelReason) {
    HostAnswer answer;
    answer.outcome = kOutcomeCancelled;
    return std::make_unique<DataCall>(std::move(answer), clock_(), clock_);
}

}  // namespace rosto::dialogue
