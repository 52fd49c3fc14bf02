#pragma once

#include <functional>
#include <iosfwd>

namespace rosto::cli {

// A progress bar drawn on `terminal` (a terminal's stream), for work of `durationMs` of media;
// empty for work too short to need one.
std::function<void(double done)> progressBar(std::ostream& terminal, double durationMs);

}  // namespace rosto::cli
