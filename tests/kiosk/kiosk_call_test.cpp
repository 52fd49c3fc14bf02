// The kiosk while a script asks the terminal's systems: the frames go on whatever the host
// does, "Um momento" covers a slow call, Cancelar leaves it, and the fleet figures count it all
// without a customer's data.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "kiosk/kiosk_harness.hpp"
#include "rosto/dialogue/input_kind.hpp"
#include "support/scripted_host.hpp"
#include "support/temp_dir.hpp"

namespace rosto::kiosk {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// The account typed and confirmed at banco's balance: the call is made.
void askForTheBalance(Harness& h) {
    ASSERT_TRUE(h.typeTheAccount("123456"));
    h.press("1");  // Sim
    h.step();
}

// The options of a kiosk that writes its fleet figures into `dir`.
KioskOptions writingFleetFigures(const test::TempDir& dir) {
    KioskOptions o;
    o.metricsFile = dir.path() / "rosto.prom";
    return o;
}

// The fleet figures as the kiosk leaves them when it stops.
std::string fleetFiguresAtTheEnd(Harness& h, const KioskOptions& o) {
    std::ostringstream out;
    h.kiosk->finish(out);
    std::ifstream in(o.metricsFile);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

TEST(KioskCall, AHostThatHangsNeitherStopsTheFramesNorTheCustomer) {
    test::ScriptedHost host("ok", test::ScriptedHost::kNever);  // a host that hangs
    test::TempDir dir;
    const KioskOptions o = writingFleetFigures(dir);
    Harness h("banco.yaml", 1920, 1080, o, false, &host);
    askForTheBalance(h);
    ASSERT_EQ(host.requests.size(), 1u);
    EXPECT_EQ(host.requests[0].service, "saldo");
    EXPECT_EQ(h.kiosk->shownReply().screen, dialogue::Reply::Screen::Waiting);
    const int before = h.heartbeats;
    ASSERT_TRUE(h.stepUntil([&] { return h.kiosk->said() == "Um momento, por favor."; }, 5, 0.05));
    EXPECT_GT(h.heartbeats - before, 10) << "frames go on while the host is asked";
    bool cancelShown = false;
    for (const auto& b : h.kiosk->lastFrame().buttons) {
        cancelShown = cancelShown || b.label == "Cancelar";
    }
    EXPECT_TRUE(cancelShown);
    h.press("5");  // a digit does nothing while the host is asked
    h.step();
    EXPECT_TRUE(h.kiosk->engine().awaitedCall());
    // the script's timeout (8 s) ends it the error way: "sistema_fora"
    ASSERT_TRUE(
        h.stepUntil([&] { return h.kiosk->engine().currentNode() == "sistema_fora"; }, 10, 0.05));
    EXPECT_TRUE(host.cancelled) << "the call is given up";
    EXPECT_THAT(h.log, testing::Contains(HasSubstr("no answer from the host in 8 s")));
    EXPECT_THAT(fleetFiguresAtTheEnd(h, o),
                HasSubstr("rosto_host_calls_total{service=\"saldo\",outcome=\"timeout\"} 1\n"));
}

TEST(KioskCall, CancelarLeavesACallAndForgetsTheCustomer) {
    test::ScriptedHost host("ok", test::ScriptedHost::kNever);  // a host that hangs
    test::TempDir dir;
    const KioskOptions o = writingFleetFigures(dir);
    Harness h("banco.yaml", 1920, 1080, o, false, &host);
    askForTheBalance(h);
    ASSERT_TRUE(h.kiosk->engine().awaitedCall());
    h.press("Escape");
    h.step();
    EXPECT_TRUE(host.cancelled);
    EXPECT_EQ(h.kiosk->engine().currentNode(), "inicio");
    EXPECT_TRUE(h.kiosk->engine().slots().empty());
    EXPECT_THAT(fleetFiguresAtTheEnd(h, o),
                HasSubstr("rosto_host_calls_total{service=\"saldo\",outcome=\"cancelled\"} 1\n"));
}

TEST(KioskCall, TheFleetFiguresCountCallsAndSessionsWithoutCustomerData) {
    test::TempDir dir;
    KioskOptions o = writingFleetFigures(dir);
    o.demo = true;
    o.passes = 2;
    Harness h("banco.yaml", 1920, 1080, o);
    ASSERT_TRUE(h.stepUntil([&] { return h.kiosk->passes() >= 2; }, 900, 0.1));
    const std::string figures = fleetFiguresAtTheEnd(h, o);
    EXPECT_THAT(figures, HasSubstr("# TYPE rosto_host_calls_total counter"));
    EXPECT_THAT(figures, HasSubstr("rosto_host_calls_total{service=\"saldo\",outcome=\"ok\"} "));
    EXPECT_THAT(figures, HasSubstr("rosto_sessions_total 2"));
    EXPECT_THAT(figures, HasSubstr("rosto_utterances_total "));
    const std::string account = dialogue::demoAnswerOf(*h.dialogue.find("conta_saldo")->ask);
    ASSERT_EQ(account.size(), 6u);
    EXPECT_THAT(figures, Not(HasSubstr(account))) << "the demo customer's account";
    EXPECT_FALSE(std::filesystem::exists(dir.path() / ("." + o.metricsFile.filename().string())));
}

TEST(KioskCall, AnOutcomeTheScriptHasNoWayForIsCountedAsOtherInAFileAllMayRead) {
    test::ScriptedHost host("inventado_pelo_host", 2);
    test::TempDir dir;
    const KioskOptions o = writingFleetFigures(dir);
    Harness h("banco.yaml", 1920, 1080, o, false, &host);
    askForTheBalance(h);
    ASSERT_TRUE(h.stepUntil([&] { return !h.kiosk->engine().awaitedCall(); }, 10, 0.05));
    const std::string figures = fleetFiguresAtTheEnd(h, o);
    EXPECT_THAT(figures,
                HasSubstr("rosto_host_calls_total{service=\"saldo\",outcome=\"other\"} 1\n"));
    EXPECT_THAT(figures, Not(HasSubstr("inventado")));
    const auto mode = std::filesystem::status(o.metricsFile).permissions();
    EXPECT_EQ(mode & std::filesystem::perms::mask,
              std::filesystem::perms::owner_read | std::filesystem::perms::owner_write |
                  std::filesystem::perms::group_read | std::filesystem::perms::others_read)
        << "node_exporter reads it as another user";
}

}  // namespace
}  // namespace rosto::kiosk
