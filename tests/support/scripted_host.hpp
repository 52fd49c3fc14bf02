#pragma once

// A terminal's host made up for a test: it answers `outcome` once it has been polled `polls`
// times, or never (polls < 0: a host that hangs), and keeps what it was asked and whether a call
// was given up.

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rosto/dialogue/host.hpp"

namespace rosto::test {

class ScriptedHost : public dialogue::Host {
  public:
    static constexpr int kNever = -1;

    ScriptedHost(std::string outcome, int polls) : outcome_(std::move(outcome)), polls_(polls) {}

    std::unique_ptr<dialogue::PendingCall> start(const dialogue::HostRequest& r) override {
        requests.push_back(r);
        return std::make_unique<Pending>(*this);
    }

    // told of a call given up: answers `cancelled` at its first poll
    std::unique_ptr<dialogue::PendingCall> cancel(const dialogue::HostRequest& r,
                                                  dialogue::CancelReason reason) override {
        cancels.push_back({r, reason});
        return std::make_unique<Told>();
    }

    std::vector<dialogue::HostRequest> requests;
    std::vector<std::pair<dialogue::HostRequest, dialogue::CancelReason>> cancels;
    bool cancelled = false;

  private:
    struct Told : dialogue::PendingCall {
        bool given = false;
        std::optional<dialogue::HostAnswer> poll() override {
            if (given) {
                return std::nullopt;
            }
            given = true;
            dialogue::HostAnswer a;
            a.outcome = dialogue::kOutcomeCancelled;
            return a;
        }
        void cancel() override {}
    };
    struct Pending : dialogue::PendingCall {
        ScriptedHost& host;
        int left;
        explicit Pending(ScriptedHost& h) : host(h), left(h.polls_) {}
        std::optional<dialogue::HostAnswer> poll() override {
            if (left < 0 || left-- > 0) {
                return std::nullopt;
            }
            dialogue::HostAnswer a;
            a.outcome = host.outcome_;
            return a;
        }
        void cancel() override { host.cancelled = true; }
    };

    std::string outcome_;
    int polls_;
};

}  // namespace rosto::test
