#pragma once

// The product's one clock type: seconds on a monotonic clock, as a function so that tests and
// simulations inject their own.

#include <functional>

namespace rosto::core {

using Clock = std::function<double()>;

// std::chrono::steady_clock in seconds: the default Clock.
double steadySeconds();

}  // namespace rosto::core
