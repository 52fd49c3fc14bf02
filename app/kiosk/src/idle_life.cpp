#include "idle_life.hpp"

#include <cmath>
#include <numbers>

namespace rosto::kiosk {

double IdleLife::breathZoom(double t) {
    return 1.0 + kBreathZoom * 0.5 * (1.0 - std::cos(2 * std::numbers::pi * t / kBreathPeriodS));
}

}  // namespace rosto::kiosk
