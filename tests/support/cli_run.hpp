#pragma once

#include <cstdlib>
#include <filesystem>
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

// The drawn presenters the kiosk keeps go to a folder of the test process's own, never the
// user's ~/.cache (a test that wants another sets XDG_CACHE_HOME itself).
inline const bool kCacheOfOurOwn = [] {
    char folder[] = "/tmp/rosto-test-cache-XXXXXX";
    if (::mkdtemp(folder) != nullptr) {
        ::setenv("XDG_CACHE_HOME", folder, 1);
        ::unsetenv("CACHE_DIRECTORY");
        static const std::string removeAtExit = folder;
        std::atexit([] { std::filesystem::remove_all(removeAtExit); });
    }
    return true;
}();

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
