#pragma once

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "rosto/cli/cli.hpp"

namespace rosto::test {

struct CliResult {
    int status;
    std::string out;
    std::string err;
};

// Removed once when the test process starts, before any test runs or sets it.
inline const bool kUserPresenterIgnored = (::unsetenv("ROSTO_PRESENTER_DIR"), true);

// Runs `rosto ARGS...` in-process against the repository's config/ folder and the build's
// built-in presenter: a ROSTO_PRESENTER_DIR from the user's environment is not used (a test that
// wants one sets it with ScopedEnv).
inline CliResult runRosto(const std::vector<std::string>& args, const std::string& stdinText = "") {
    ::setenv("ROSTO_CONFIG_DIR", ROSTO_SOURCE_CONFIG_DIR, 1);

    std::istringstream in(stdinText);
    std::ostringstream out;
    std::ostringstream err;
    const int status = cli::runCli(args, in, out, err);
    return {status, out.str(), err.str()};
}

// The short name the CLI tests use.
inline CliResult run(const std::vector<std::string>& args, const std::string& stdinText = "") {
    return runRosto(args, stdinText);
}

}  // namespace rosto::test
