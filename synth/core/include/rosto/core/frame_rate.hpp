#pragma once

// Frames per second: one range for everything that makes frames (rosto say --out, render, soak,
// the video exporter, the kiosk's recording), and the kiosk's refresh rate, from which its frame
// period and the speech's lead over the picture are derived.

#include "rosto/core/clock.hpp"

namespace rosto::core {

inline constexpr int kMinFps = 1;
inline constexpr int kMaxFps = 240;

inline constexpr bool validFps(double fps) {
    return fps >= kMinFps && fps <= kMaxFps;
}

// The kiosk's display: a frame each refresh (SDL's vsync, or the loop's own pacing without it).
// 60 Hz where the display does not say (a driver may report 0).
inline constexpr double kKioskRefreshHz = 60;

// The refresh rate a display reports, where the loop can keep it; the kiosk's default otherwise.
inline constexpr double usableRefreshHz(double reportedHz) {
    return reportedHz >= 24 && reportedHz <= kMaxFps ? reportedHz : kKioskRefreshHz;
}

inline constexpr Seconds framePeriodAt(double hz) {
    return Seconds(1.0 / hz);
}

}  // namespace rosto::core
