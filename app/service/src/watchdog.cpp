#include "rosto/service/watchdog.hpp"

#include <utility>

namespace rosto::service {

WatchdogPinger::WatchdogPinger(core::Seconds interval, core::Clock clock,
                               std::function<void()> ping)
    : period_(interval / 2), clock_(std::move(clock)), ping_(std::move(ping)) {}

void WatchdogPinger::alive() {
    const core::Seconds now = clock_();
    if (lastPing_ && now - *lastPing_ < period_) {
        return;
    }
    lastPing_ = now;
    ++pings_;
    ping_();
}

}  // namespace rosto::service
