#pragma once

// Where non-fatal problems go (an unknown phoneme, dropped characters, a lost audio device): the
// caller decides, the libraries only report.

#include <functional>
#include <iosfwd>
#include <string>

namespace rosto::core {

using WarningSink = std::function<void(const std::string&)>;

// The operator's journal (systemd's, through stderr): routine records, one a call (the start,
// each utterance's figures, a session ending, the stop), node names and figures only. Not a
// warning: a journal record says that all is well as often as not.
using JournalSink = std::function<void(const std::string&)>;

// A sink writing "rosto: warning: MESSAGE" lines to `stream` (which must outlive the sink).
WarningSink warningsTo(std::ostream& stream);

}  // namespace rosto::core
