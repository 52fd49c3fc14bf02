#include "rosto/service/watchdog.hpp"

#include <utility>

namespace rosto::service {

WatchdogPinger::WatchdogPinger(double intervalS, core::Clock clock, std::function<void()> ping)
    : periodS_(intervalS / 2), clock_(std::move(clock)), ping_(std::move(ping)) {}

void WatchdogPinger::alive() {
    const double now = clock_();
    if (lastPingS_ >= 0 && now - lastPingS_ < periodS_) {
        return;
    }
    lastPingS_ = now;
    ++pings_;
    ping_();
}

}  // namespace rosto::service
