#pragma once

// Where non-fatal problems go (an unknown phoneme, dropped characters, a lost audio device): the
// caller decides, the libraries only report.

#include <functional>
#include <iosfwd>
#include <string>

namespace rosto::core {

using WarningSink = std::function<void(const std::string&)>;

// A sink writing "rosto: warning: MESSAGE" lines to `stream` (which must outlive the sink).
WarningSink warningsTo(std::ostream& stream);

}  // namespace rosto::core
