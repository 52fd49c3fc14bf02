#pragma once

// Talking to systemd (sd_notify): a no-op where the program was not started by it.

#include <optional>
#include <string>

#include "rosto/core/clock.hpp"

namespace rosto::service {

// The watchdog interval systemd asks this process for (WatchdogSec=, as WATCHDOG_USEC);
// none when there is no watchdog or it is meant for another process.
std::optional<core::Seconds> systemdWatchdogInterval();

// Sends `state` ("READY=1", "STOPPING=1", "WATCHDOG=1", "STATUS=...") to systemd's notification
// socket; false when there is none (not a Type=notify service).
bool notifySystemd(const std::string& state);

// A SIGTERM or SIGINT asks the kiosk to stop (a flag the loop reads each frame); the default
// action comes back after the first, so a second signal ends a process that no longer answers.
void stopOnTerminationSignals();
bool stopRequested();

// The process writes no core dump (RLIMIT_CORE 0) and is not dumpable (no core, no ptrace by
// another process of the same user): a crash of the kiosk leaves no copy of what customers
// typed on disk. False when the system refused.
bool forbidCoreDumps();

}  // namespace rosto::service
