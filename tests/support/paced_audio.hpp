#pragma once

// The one paced sound device here: a PulseAudio server of the test's own, with a null sink, on a
// private socket in the test's folder, reached by PortAudio through ALSA's `pulse` plugin, as on
// most Linux terminals (PulseAudio, or PipeWire's pulse server). It plays at the real rate, so
// whatever waits for a sound to be heard waits as it would on a terminal. Must start before
// PortAudio starts in the process (each test runs in a process of its own).
//
// Where the server cannot start (pulseaudio or libasound2-plugins not installed) the test is
// skipped with a message; in CI (CI=true) that is a failure, as CI installs both.

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "support/quiet_audio.hpp"
#include "support/temp_dir.hpp"

extern char** environ;

namespace rosto::test {

class PulseNullSink {
  public:
    // Starts the server in `dir` and points ALSA and PULSE_SERVER at it. ok() says whether it
    // runs; why() says what is missing when it does not.
    explicit PulseNullSink(const TempDir& dir) : dir_(dir.path()) {
        const std::string socket = (dir_ / "pulse.sock").string();
        server_ = "unix:" + socket;
        if (!std::filesystem::exists("/usr/bin/pulseaudio")) {
            why_ = "pulseaudio is not installed (Debian: pulseaudio)";
            return;
        }
        if (!hasAlsaPulsePlugin()) {
            why_ = "ALSA's pulse plugin is not installed (Debian: libasound2-plugins)";
            return;
        }
        std::ofstream(dir_ / "pa.pa") << "load-module module-null-sink sink_name=nulls\n"
                                         "load-module module-native-protocol-unix "
                                         "auth-anonymous=1 socket="
                                      << socket << "\nset-default-sink nulls\n";
        std::ofstream(dir_ / "asound.conf") << "pcm.!default { type pulse }\n"
                                               "ctl.!default { type pulse }\n";
        // The server's own state (pid file, cookie, runtime folder) in the test's folder: tests
        // running side by side each have a server of their own.
        const std::string home = dir_.string();
        ::setenv("HOME", home.c_str(), 1);
        ::setenv("XDG_CONFIG_HOME", home.c_str(), 1);
        ::setenv("XDG_RUNTIME_DIR", home.c_str(), 1);
        ::setenv("PULSE_RUNTIME_PATH", home.c_str(), 1);
        ::setenv("PULSE_STATE_PATH", home.c_str(), 1);
        const std::string script = (dir_ / "pa.pa").string();
        const std::string log = (dir_ / "pulseaudio.log").string();
        std::vector<std::string> args = {
            "/usr/bin/pulseaudio",     "-n", "-F", script, "--exit-idle-time=-1", "--daemonize=no",
            "--log-target=file:" + log};
        std::vector<char*> argv;
        for (auto& a : args) {
            argv.push_back(a.data());
        }
        argv.push_back(nullptr);
        // The server is not the program under test: a sanitizer preloaded into the tests is
        // not preloaded into it.
        std::vector<char*> env;
        for (char** e = environ; *e != nullptr; ++e) {
            if (std::string(*e).rfind("LD_PRELOAD=", 0) != 0) {
                env.push_back(*e);
            }
        }
        env.push_back(nullptr);
        if (::posix_spawn(&pid_, argv[0], nullptr, nullptr, argv.data(), env.data()) != 0) {
            pid_ = -1;
            why_ = "pulseaudio could not be started";
            return;
        }
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(15);
        while (!std::filesystem::exists(socket)) {
            int status = 0;
            if (::waitpid(pid_, &status, WNOHANG) == pid_) {
                pid_ = -1;
                why_ = "pulseaudio exited at start (see " + log + ")";
                return;
            }
            if (std::chrono::steady_clock::now() > deadline) {
                why_ = "pulseaudio made no socket in 15 s";
                return;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        useAlsaConfigFile(dir_, dir_ / "asound.conf");
        ::setenv("PULSE_SERVER", server_.c_str(), 1);
        ok_ = true;
    }
    ~PulseNullSink() {
        if (pid_ > 0) {
            ::kill(pid_, SIGTERM);
            int status = 0;
            ::waitpid(pid_, &status, 0);
        }
    }
    PulseNullSink(const PulseNullSink&) = delete;
    PulseNullSink& operator=(const PulseNullSink&) = delete;

    bool ok() const { return ok_; }
    const std::string& why() const { return why_; }
    // unix:DIR/pulse.sock, for PULSE_SERVER
    const std::string& server() const { return server_; }
    // The ALSA configuration that reaches the server, for ALSA_CONFIG_PATH of a child process.
    std::string alsaConfigPath() const {
        return "/usr/share/alsa/alsa.conf:" + (dir_ / "asound.conf").string();
    }

    // Suspends (true) or resumes the sink, as a power manager or another program can: a device
    // that stops taking samples. False where pactl is missing or refused.
    bool suspend(bool on) const {
        const std::string command = "env -u LD_PRELOAD pactl -s '" + server_ +
                                    "' suspend-sink nulls " + (on ? "1" : "0") + " >/dev/null 2>&1";
        return std::system(command.c_str()) == 0;
    }

  private:
    static bool hasAlsaPulsePlugin() {
        std::error_code e;
        for (const auto& lib : std::filesystem::directory_iterator("/usr/lib", e)) {
            if (std::filesystem::exists(lib.path() / "alsa-lib/libasound_module_pcm_pulse.so", e)) {
                return true;
            }
        }
        return false;
    }

    std::filesystem::path dir_;
    std::string server_;
    pid_t pid_ = -1;
    bool ok_ = false;
    std::string why_;
};

inline bool pacedDeviceRequired() {
    const char* ci = std::getenv("CI");
    return ci != nullptr && std::string(ci) == "true";
}

}  // namespace rosto::test

// In a test body: starts the paced device as `sink`, or skips (fails in CI) saying why not.
#define ROSTO_PACED_DEVICE(sink, dir)                                                   \
    ::rosto::test::PulseNullSink sink(dir);                                             \
    if (!sink.ok()) {                                                                   \
        if (::rosto::test::pacedDeviceRequired()) {                                     \
            FAIL() << "the paced sound device is needed in CI: " << sink.why();         \
        }                                                                               \
        GTEST_SKIP() << "no paced sound device (PulseAudio null sink): " << sink.why(); \
    }
