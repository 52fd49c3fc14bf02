#pragma once

// The product's one clock type: seconds on a monotonic clock, as a function so that tests and
// simulations inject their own.

#include <chrono>
#include <functional>

namespace rosto::core {

// Durations where a slip between milliseconds and seconds would be silent: the compiler
// converts between them and refuses a bare number.
using Seconds = std::chrono::duration<double>;
using Millis = std::chrono::duration<double, std::milli>;

// A clock's reading: seconds since some fixed instant of that clock's own.
using Clock = std::function<Seconds()>;

// std::chrono::steady_clock in seconds: the default Clock.
Seconds steadySeconds();

}  // namespace rosto::core
