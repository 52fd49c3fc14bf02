#pragma once

// The systemd watchdog, pinged from the render loop: a loop that hangs stops the pings, and
// systemd restarts the service (a process that is alive but stuck is as dead to a customer).

#include <functional>
#include <optional>

#include "rosto/core/clock.hpp"

namespace rosto::service {

class WatchdogPinger {
  public:
    // Pings through `ping` at most every `interval` / 2 (systemd's advice), on `clock`.
    WatchdogPinger(core::Seconds interval, core::Clock clock, std::function<void()> ping);

    // The loop made progress (a frame was shown): pings when half the interval has passed
    // since the last ping. Cheap enough to call every frame.
    void alive();

    int pings() const { return pings_; }
    core::Seconds period() const { return period_; }

  private:
    core::Seconds period_;
    core::Clock clock_;
    std::function<void()> ping_;
    std::optional<core::Seconds> lastPing_;
    int pings_ = 0;
};

}  // namespace rosto::service
