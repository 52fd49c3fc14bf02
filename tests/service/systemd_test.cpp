// sd_notify through libsystemd for real: a datagram socket of the test's own plays systemd.

#include "rosto/service/systemd.hpp"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <csignal>
#include <cstring>

#include "support/scoped_env.hpp"
#include "support/temp_dir.hpp"

namespace rosto::service {
namespace {

class FakeSystemd {
  public:
    explicit FakeSystemd(const std::filesystem::path& path) {
        fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
        sockaddr_un address{};
        address.sun_family = AF_UNIX;
        std::strncpy(address.sun_path, path.c_str(), sizeof address.sun_path - 1);
        EXPECT_EQ(::bind(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
        timeval timeout{2, 0};
        ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    }
    ~FakeSystemd() { ::close(fd_); }
    std::string receive() {
        char buffer[512];
        const ssize_t n = ::recv(fd_, buffer, sizeof buffer, 0);
        return n > 0 ? std::string(buffer, static_cast<size_t>(n)) : std::string();
    }

  private:
    int fd_ = -1;
};

TEST(Systemd, NotifiesTheSocketSystemdGivesAndNothingWithoutOne) {
    test::TempDir dir;
    const auto socket = dir.path() / "notify";
    FakeSystemd systemd(socket);
    {
        const test::ScopedEnv env("NOTIFY_SOCKET", socket.c_str());
        EXPECT_TRUE(notifySystemd("READY=1"));
        EXPECT_EQ(systemd.receive(), "READY=1");
        EXPECT_TRUE(notifySystemd("WATCHDOG=1"));
        EXPECT_EQ(systemd.receive(), "WATCHDOG=1");
    }
    const test::ScopedEnv none("NOTIFY_SOCKET", nullptr);
    EXPECT_FALSE(notifySystemd("READY=1"));  // not a service: nothing to tell
}

TEST(Systemd, TheWatchdogIntervalIsTheOneSystemdSetForThisProcess) {
    const test::ScopedEnv usec("WATCHDOG_USEC", "4000000");
    {
        const test::ScopedEnv pid("WATCHDOG_PID", std::to_string(::getpid()).c_str());
        ASSERT_TRUE(systemdWatchdogInterval().has_value());
        EXPECT_DOUBLE_EQ(systemdWatchdogInterval()->count(), 4.0);
    }
    {
        const test::ScopedEnv other("WATCHDOG_PID", std::to_string(::getpid() + 1).c_str());
        EXPECT_FALSE(systemdWatchdogInterval().has_value()) << "meant for another process";
    }
    const test::ScopedEnv off("WATCHDOG_USEC", nullptr);
    EXPECT_FALSE(systemdWatchdogInterval().has_value());
}

TEST(Systemd, ASigtermAsksForAStopAndASecondOneIsTheDefault) {
    stopOnTerminationSignals();
    EXPECT_FALSE(stopRequested());
    std::raise(SIGTERM);
    EXPECT_TRUE(stopRequested());
    EXPECT_EQ(std::signal(SIGTERM, SIG_DFL), SIG_DFL) << "the handler gave the default back";
    stopOnTerminationSignals();  // a new session starts with no stop pending
    EXPECT_FALSE(stopRequested());
    std::signal(SIGTERM, SIG_DFL);
    std::signal(SIGINT, SIG_DFL);
}

}  // namespace
}  // namespace rosto::service
