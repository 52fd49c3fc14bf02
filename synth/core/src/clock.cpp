#include "rosto/core/clock.hpp"

#include <chrono>

namespace rosto::core {

Seconds steadySeconds() {
    return std::chrono::steady_clock::now().time_since_epoch();
}

}  // namespace rosto::core
