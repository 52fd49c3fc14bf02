#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace rosto::cli {

// Exit statuses of the `rosto` command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   // internal or environment failure
inline constexpr int kExitBadInput = 2;  // bad arguments or malformed input files

// Runs `rosto ARGS...` (args excludes the program name). Output goes to `out` only on success;
// `errIsTerminal` allows a progress bar on `err`.
int runCli(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
           std::ostream& err, bool errIsTerminal = false);

}  // namespace rosto::cli
