#include "rosto/service/systemd.hpp"

#include <sys/prctl.h>
#include <sys/resource.h>
#include <systemd/sd-daemon.h>

#include <atomic>
#include <csignal>
#include <cstdint>

namespace rosto::service {

namespace {

std::atomic<bool> stopFlag{false};
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");

extern "C" void onTerminationSignal(int signal) {
    stopFlag.store(true);
    std::signal(signal, SIG_DFL);
}

}  // namespace

std::optional<core::Seconds> systemdWatchdogInterval() {
    uint64_t usec = 0;
    if (sd_watchdog_enabled(0, &usec) <= 0 || usec == 0) {
        return std::nullopt;
    }
    return std::chrono::microseconds(usec);
}

bool notifySystemd(const std::string& state) {
    return sd_notify(0, state.c_str()) > 0;
}

void stopOnTerminationSignals() {
    stopFlag.store(false);
    std::signal(SIGTERM, onTerminationSignal);
    std::signal(SIGINT, onTerminationSignal);
}

bool stopRequested() {
    return stopFlag.load();
}

bool forbidCoreDumps() {
    const rlimit none{0, 0};
    const bool limited = ::setrlimit(RLIMIT_CORE, &none) == 0;
    return ::prctl(PR_SET_DUMPABLE, 0, 0, 0, 0) == 0 && limited;
}

}  // namespace rosto::service
