#pragma once

// Frames per second: one range for everything that makes frames (rosto say --out, render, soak,
// the video exporter, the kiosk's recording), and the kiosk's refresh rate, from which its frame
// period and the speech's lead over the picture are derived.

namespace rosto::core {

inline constexpr int kMinFps = 1;
inline constexpr int kMaxFps = 240;

inline constexpr bool validFps(double fps) {
    return fps >= kMinFps && fps <= kMaxFps;
}

// The kiosk's display: a frame each refresh (SDL's vsync, or the loop's own pacing without it).
inline constexpr double kKioskRefreshHz = 60;

}  // namespace rosto::core
