// The kiosk while a script asks the terminal's systems: the frames go on whatever the host
// does, "Um momento" covers a slow call, Cancelar leaves it, and the fleet figures count it all
// without a customer's data.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "kiosk/kiosk_harness.hpp"
#include "rosto/dialogue/input_kind.hpp"
#include "support/scripted_host.hpp"
#include "support/temp_dir.hpp"
#include "support/wording.hpp"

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
    EXPECT_THAT(h.log, testing::Contains(HasSubstr("the host gave no answer to saldo in 8 s")));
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

// recarga, a customer arrived and past the welcome: a menu's option is pressed by its key.
void choose(Harness& h, const char* key, const std::string& reaching) {
    h.press(key);
    h.step();
    ASSERT_TRUE(h.stepUntil([&] { return h.kiosk->engine().currentNode() == reaching; }, 15, 0.05))
        << "at " << h.kiosk->engine().currentNode() << ", not " << reaching;
}

bool logged(const Harness& h, const std::string& text) {
    return std::any_of(h.log.begin(), h.log.end(),
                       [&](const std::string& l) { return l.find(text) != std::string::npos; });
}

// Issue 45, point 1: the customer's cancel during a call is the host's to hear, and a step
// that moves money cannot be cancelled at all.
TEST(KioskCall, ACustomersCancelIsToldToTheHostAndTheCreditCannotBeCancelled) {
    test::ScriptedHost host("ok", test::ScriptedHost::kNever);  // the card reader waits
    Harness h("recarga.yaml", 1920, 1080, {}, false, &host);
    h.kiosk->display().simulateTouch(0.5, 0.3);
    h.step();
    ASSERT_TRUE(h.speakUntilDone());
    choose(h, "1", "aproxime");
    h.press("Escape");
    h.step();
    EXPECT_EQ(h.kiosk->engine().currentNode(), "mais") << "by the script's on: cancelled";
    ASSERT_EQ(host.cancels.size(), 1u);
    EXPECT_EQ(host.cancels[0].first.service, "leitor_cartao");
    EXPECT_EQ(host.cancels[0].second, dialogue::CancelReason::Customer);
    EXPECT_EQ(host.cancels[0].first.id, host.requests[0].id) << "the cancel names the call";
    h.step();
    EXPECT_TRUE(logged(h,
                       "call leitor_cartao given up at node aproxime (the customer's "
                       "Cancelar): the host is told"));
    EXPECT_TRUE(logged(h, "the host answered the cancel of leitor_cartao: cancelled"));
}

TEST(KioskCall, AHostsOwnTimeoutIsToldAsACancelToo) {
    test::ScriptedHost host("timeout", 3);  // the transport's deadline before the engine's
    Harness h("recarga.yaml", 1920, 1080, {}, false, &host);
    h.kiosk->display().simulateTouch(0.5, 0.3);
    h.step();
    ASSERT_TRUE(h.speakUntilDone());
    choose(h, "1", "aproxime");
    ASSERT_TRUE(h.stepUntil([&] { return !host.cancels.empty(); }, 20, 0.05));
    EXPECT_EQ(host.cancels[0].second, dialogue::CancelReason::Timeout);
    EXPECT_EQ(host.cancels[0].first.service, "leitor_cartao");
}

TEST(KioskCall, DuringTheCreditCancelarIsGreyedAndItsKeySaysWhy) {
    Harness h("recarga.yaml");  // the demo data: the card, the PIN pad, the credit in turn
    h.kiosk->display().simulateTouch(0.5, 0.3);
    h.step();
    ASSERT_TRUE(h.speakUntilDone());
    choose(h, "1", "aproxime");
    ASSERT_TRUE(h.stepUntil([&] { return h.kiosk->engine().currentNode() == "valor"; }, 30, 0.05));
    ASSERT_TRUE(h.speakUntilDone());
    choose(h, "2", "confirma");
    ASSERT_TRUE(h.speakUntilDone());
    choose(h, "1", "pagamento");
    ASSERT_TRUE(
        h.stepUntil([&] { return h.kiosk->engine().currentNode() == "creditando"; }, 30, 0.05));
    const ui::ButtonView* cancel = buttonLabelled(h.kiosk->lastFrame(), "Cancelar");
    h.step();
    cancel = buttonLabelled(h.kiosk->lastFrame(), "Cancelar");
    ASSERT_NE(cancel, nullptr) << "where it always is";
    EXPECT_FALSE(cancel->enabled) << "greyed: money is moving";
    const std::string why = test::shippedWording().callNoCancel;
    EXPECT_THAT(h.kiosk->shownReply().caption, HasSubstr(why));
    h.touch(cancel->rect);
    h.press("Escape");
    h.step();
    EXPECT_EQ(h.kiosk->engine().currentNode(), "creditando");
    EXPECT_TRUE(h.kiosk->engine().awaitedCall()) << "the credit goes on";
    EXPECT_TRUE(h.stepUntil([&] { return h.kiosk->said() == why; }, 5, 0.05))
        << "the red key says why it does nothing";
    ASSERT_TRUE(h.stepUntil([&] { return h.kiosk->engine().currentNode() == "mais"; }, 30, 0.05));
    EXPECT_THAT(h.kiosk->shownReply().caption, HasSubstr("Recarga de R$ 20,00 gravada"));
    EXPECT_FALSE(logged(h, "given up"));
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
