#pragma once

// Figures of the running process, for the soak and the kiosk's --stats.

#include <string>

namespace rosto::core {

// A figure of /proc/self/status in kB ("VmRSS"; "RssAnon": the process's own memory, without
// the shared libraries' code, such as a software GL driver's); 0 where there is none.
double processStatusKb(const std::string& field);

}  // namespace rosto::core
