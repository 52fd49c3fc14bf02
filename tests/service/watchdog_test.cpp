#include "rosto/service/watchdog.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace rosto::service {
namespace {

// The render loop on a fake clock: 25 frames a second for 10 s, then stuck for 10 s, then
// running again.
TEST(WatchdogPinger, PingsEveryHalfIntervalWhileTheLoopRunsAndStopsWhenItHangs) {
    double now = 100;
    std::vector<double> pings;
    WatchdogPinger watchdog(
        core::Seconds(2.0), [&] { return core::Seconds(now); }, [&] { pings.push_back(now); });
    EXPECT_DOUBLE_EQ(watchdog.period().count(), 1.0);
    const auto run = [&](double seconds) {
        for (const double end = now + seconds; now < end - 1e-9; now += 0.04) {
            watchdog.alive();
        }
    };
    run(10);
    ASSERT_EQ(pings.size(), 10u);  // at 100, 101.0x, ... every second
    EXPECT_DOUBLE_EQ(pings.front(), 100);
    for (size_t i = 1; i < pings.size(); ++i) {
        EXPECT_GE(pings[i] - pings[i - 1], 1.0 - 1e-9);
        EXPECT_LE(pings[i] - pings[i - 1], 1.04 + 1e-9);  // never more than a frame late
    }
    now += 10;  // the loop hangs: nothing calls alive(), so no ping goes out
    EXPECT_EQ(pings.size(), 10u);
    run(0.04);  // it comes back: the first frame pings at once
    ASSERT_EQ(pings.size(), 11u);
    EXPECT_NEAR(pings.back(), now - 0.04, 1e-9);
    EXPECT_EQ(watchdog.pings(), 11);
}

}  // namespace
}  // namespace rosto::service
