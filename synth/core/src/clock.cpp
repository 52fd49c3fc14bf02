#include "rosto/core/clock.hpp"

#include <chrono>

namespace rosto::core {

double steadySeconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

}  // namespace rosto::core
