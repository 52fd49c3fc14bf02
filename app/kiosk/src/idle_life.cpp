#include "idle_life.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rosto::kiosk {

double IdleLife::breathZoom(double t) {
    return 1.0 + kBreathZoom * 0.5 * (1.0 - std::cos(2 * std::numbers::pi * t / kBreathPeriodS));
}

bool lipReadingKeyWithin(const synth::VisemeTrack& track, const synth::PhoneticTables& tables,
                         double fromMs, double toMs) {
    return std::any_of(track.keys.begin(), track.keys.end(), [&](const synth::KeyPose& k) {
        return k.timeMs >= fromMs && k.timeMs <= toMs && tables.isLipReadingKey(k.viseme);
    });
}

}  // namespace rosto::kiosk
