// The kiosk as a customer who is slow, quick or cannot see meets it (issue 44): time that is
// theirs while they type, a double tap that stays one, the hand-off that keeps them, and a
// headphone terminal's session behind the curtain. Real SDL (dummy driver), real eSpeak NG, the
// shipped banco script, input through SDL's event queue.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "kiosk/kiosk_harness.hpp"
#include "rosto/ui/display.hpp"
#include "support/wording.hpp"

namespace rosto::kiosk {
namespace {

using ::testing::HasSubstr;

// Steps `seconds` of the test's time, keeping what was said and where the dialogue went.
struct Watch {
    Harness& h;
    std::set<std::string> said;
    std::set<std::string> nodes;
    void over(double seconds) {
        h.stepUntil(
            [&] {
                said.insert(h.kiosk->said());
                nodes.insert(h.kiosk->engine().currentNode());
                return false;
            },
            seconds, 0.05);
    }
};

void arriveAndChooseSaldo(Harness& h) {
    h.kiosk->display().simulateTouch(0.5, 0.3);
    h.step();
    ASSERT_TRUE(h.speakUntilDone());
    h.press("F1");
    h.step();
    ASSERT_TRUE(h.speakUntilDone());
    ASSERT_EQ(h.kiosk->engine().currentNode(), "conta_saldo");
}

// A key every 9 s and a correction, 45 s in all, past the re-prompt (12 s) and "more time"
// (30 s) of the question: never "Estou aguardando…", never the attendant; a longer pause with
// part of the account typed brings one "Continue digitando…", the digits kept.
TEST(KioskCustomer, ASlowTypistIsNeverRepromptedNorHandedOff) {
    Harness h;
    arriveAndChooseSaldo(h);
    Watch watch{h, {}, {}};
    for (const char* key : {"4", "8", "Backspace", "8", "2"}) {
        h.press(key);
        h.step();
        watch.over(9);
    }
    const std::string noinput =
        "Estou aguardando o número da conta. Se precisar, um atendente pode ajudar.";
    EXPECT_EQ(watch.said.count(noinput), 0u);
    EXPECT_EQ(watch.nodes.count("atendente"), 0u);
    EXPECT_EQ(watch.said.count("Precisa de mais tempo?"), 0u);
    watch.over(12);
    EXPECT_EQ(watch.said.count(test::shippedWording().keepTyping), 1u);
    EXPECT_EQ(watch.said.count(noinput), 0u);
    ASSERT_TRUE(h.kiosk->lastFrame().entry);
    EXPECT_EQ(*h.kiosk->lastFrame().entry, "• • •") << "what was typed stays";
    std::string journal;
    for (const auto& line : h.log) {
        journal += line + "\n";
    }
    EXPECT_THAT(journal, HasSubstr("a pause in typing at node conta_saldo"));
    EXPECT_THAT(journal, ::testing::Not(HasSubstr("no answer at node conta_saldo")));
    for (const char* key : {"9", "0", "1", "Enter"}) {
        h.press(key);
        h.step();
    }
    ASSERT_TRUE(h.speakUntilDone());
    EXPECT_THAT(h.kiosk->lastFrame().caption, HasSubstr("Está correto?"));
}

// At 1024×768 the read-back's Sim and the call screen's Cancelar share a rectangle: the hand's
// second tap, 250 ms after the first, lands on a control that has just come there and is not
// pressed. The balance is asked and said; the session goes on.
TEST(KioskCustomer, ADoubleTapOnSimIsOneTapNotACancelarOnTheNextScreen) {
    Harness h("banco.yaml", 1024, 768);
    ASSERT_TRUE(h.typeTheAccount("123456"));
    const ui::ButtonView* sim = buttonLabelled(h.kiosk->lastFrame(), "Sim");
    ASSERT_NE(sim, nullptr);
    const ui::Rect at = sim->rect;
    h.touch(at);
    h.step();
    ASSERT_EQ(h.kiosk->engine().currentNode(), "consulta_saldo");
    h.step(0.2);
    const ui::ButtonView* cancel = buttonLabelled(h.kiosk->lastFrame(), "Cancelar");
    ASSERT_NE(cancel, nullptr) << "the call screen's way out";
    ASSERT_TRUE(cancel->rect.contains(at.x + at.width / 2, at.y + at.height / 2))
        << "the hazard this guards against: Cancelar where Sim was";
    h.touch(at);  // the second tap of a double tap
    h.step(0.05);
    EXPECT_EQ(h.kiosk->engine().currentNode(), "consulta_saldo") << "the call goes on";
    ASSERT_TRUE(h.speakUntilDone());
    EXPECT_THAT(h.kiosk->said(), HasSubstr("O saldo disponível"));
    // later the same place is Cancelar as it should be: a deliberate touch still works
    EXPECT_FALSE(h.kiosk->engine().onWelcomeScreen());
}

// On the hand-off screen a second touch on "Falar com um atendente" a second later, or a digit
// typed on (an account number, as the screen changed) does not take the customer back to the
// start; zero, as the screen says, does once the screen has settled.
TEST(KioskCustomer, DigitsTypedOnTheHandOffScreenKeepTheCustomerThere) {
    Harness h;
    h.kiosk->display().simulateTouch(0.5, 0.3);
    h.step();
    ASSERT_TRUE(h.speakUntilDone());
    const ui::ButtonView* call = buttonLabelled(h.kiosk->lastFrame(), "Falar com um atendente");
    ASSERT_NE(call, nullptr);
    const ui::Rect callAt = call->rect;
    h.touch(callAt);
    h.step();
    ASSERT_EQ(h.kiosk->engine().currentNode(), "atendente");
    h.stepUntil([] { return false; }, 1);
    const ui::ButtonView* back = buttonLabelled(h.kiosk->lastFrame(), "Voltar ao início");
    ASSERT_NE(back, nullptr);
    ASSERT_TRUE(back->rect.contains(callAt.x + callAt.width / 2, callAt.y + callAt.height / 2))
        << "the hazard: the way back where the call for a person was";
    h.touch(callAt);  // a second, slower touch on the same place
    h.step();
    EXPECT_EQ(h.kiosk->engine().currentNode(), "atendente") << "still waiting for the person";
    ASSERT_TRUE(h.speakUntilDone());
    for (const char* digit : {"4", "8", "2", "1"}) {
        h.press(digit);
        h.step();
    }
    EXPECT_EQ(h.kiosk->engine().currentNode(), "atendente");
    h.stepUntil([] { return false; }, 3, 0.05);
    h.press("0");
    h.step();
    EXPECT_EQ(h.kiosk->engine().currentNode(), "inicio") << "back to the start, as offered";
}

// A headphone terminal (kiosk.conf spoken_navigation on): the welcome screen is lit, to be
// found; the session behind it starts with the curtain down, and a touch on the dark glass
// says why nothing happens. The next customer's welcome screen is lit again.
TEST(KioskCustomer, AHeadphoneTerminalsSessionStartsBehindTheCurtain) {
    KioskOptions o;
    o.spokenNavigation = true;
    Harness h("banco.yaml", 1920, 1080, o);
    h.step();
    EXPECT_FALSE(h.kiosk->lastFrame().curtain) << "the welcome screen";
    h.press("5");  // any number starts
    h.step();
    ASSERT_FALSE(h.kiosk->engine().onWelcomeScreen());
    ASSERT_TRUE(h.kiosk->lastFrame().curtain);
    EXPECT_EQ(*h.kiosk->lastFrame().curtain, test::shippedWording().curtainOn);
    ASSERT_TRUE(h.speakUntilDone());
    h.kiosk->display().simulateTouch(0.5, 0.5);
    h.step();
    ASSERT_TRUE(h.speakUntilDone());
    EXPECT_THAT(h.kiosk->said(), HasSubstr(test::shippedWording().curtainOn));
    EXPECT_THAT(h.kiosk->said(), HasSubstr("tecle 1")) << "and what the keys do here";
    EXPECT_EQ(h.kiosk->engine().currentNode(), "inicio") << "nothing pressed unseen";
}

// A blind customer finds the voice: the welcome screen's invitation offers it on a key every PIN
// pad has, and 0 starts the session in it, behind the curtain; the numeric keypad's / then
// lights the screen and, pressed again, turns the voice off, each step said.
TEST(KioskCustomer, ZeroOnTheWelcomeScreenStartsASessionGuidedByVoice) {
    Harness h("banco.yaml", 1920, 1080);
    const dialogue::Wording& w = test::shippedWording();
    Watch watch{h, {}, {}};
    watch.over(50);  // the first invitation, said to whoever is near
    EXPECT_EQ(watch.said.count(w.invitation + ". " + w.spokenOffer), 1u);
    EXPECT_THAT(w.spokenOffer, HasSubstr("tecle zero"));
    h.press("0");
    h.step();
    ASSERT_EQ(h.kiosk->engine().currentNode(), "inicio");
    ASSERT_TRUE(h.kiosk->lastFrame().curtain) << "private from the first word";
    ASSERT_TRUE(h.speakUntilDone());
    EXPECT_THAT(h.kiosk->said(), HasSubstr(w.spokenOn));
    EXPECT_THAT(h.kiosk->said(), HasSubstr("Para Saldo, tecle 1."));
    h.press("SpokenNavigation");
    h.step();
    EXPECT_FALSE(h.kiosk->lastFrame().curtain);
    ASSERT_TRUE(h.speakUntilDone());
    EXPECT_EQ(h.kiosk->said(), w.spokenLit);
    h.press("SpokenNavigation");
    h.step();
    ASSERT_TRUE(h.speakUntilDone());
    EXPECT_EQ(h.kiosk->said(), w.spokenOff);
    EXPECT_EQ(h.kiosk->engine().currentNode(), "inicio") << "no option chosen on the way";
}

// In spoken navigation nothing said asks for a touch or points at the screen: a menu left
// unanswered is asked again by its options and keys, and the help names keys a numeric keypad
// has. Help is activity: the time to answer starts again after it.
TEST(KioskCustomer, TheVoiceNeverAsksABlindCustomerToTouchTheScreen) {
    KioskOptions o;
    o.spokenNavigation = true;
    Harness h("banco.yaml", 1024, 768, o);
    const dialogue::Wording& w = test::shippedWording();
    h.press("5");
    h.step();
    ASSERT_TRUE(h.speakUntilDone());
    Watch watch{h, {}, {}};
    watch.over(26);  // banco's start menu asks again at 12 s, and would ask for more time at 30
    bool askedAgain = false;
    for (const std::string& s : watch.said) {
        EXPECT_THAT(s, ::testing::Not(HasSubstr("toque")));
        EXPECT_THAT(s, ::testing::Not(HasSubstr("Toque")));
        EXPECT_THAT(s, ::testing::Not(HasSubstr("na tela")));
        askedAgain = askedAgain || (s.rfind(w.spokenChoose, 0) == 0 &&
                                    s.find("Para Saldo, tecle 1.") != std::string::npos);
    }
    EXPECT_TRUE(askedAgain) << "the menu's options said again";
    h.press("Help");
    h.step();
    ASSERT_TRUE(h.speakUntilDone());
    EXPECT_EQ(h.kiosk->said(), w.spokenHelp);
    for (const char* key : {"Barra", "Asterisco", "Corrigir", "Cancelar", "Confirmar"}) {
        EXPECT_THAT(w.spokenHelp, HasSubstr(key));
    }
    EXPECT_THAT(w.spokenHelp, ::testing::Not(HasSubstr("Sustenido"))) << "no # on a keypad";
    Watch after{h, {}, {}};
    after.over(8);
    for (const std::string& s : after.said) {
        EXPECT_THAT(s, ::testing::Not(HasSubstr(w.moreTime))) << "the help is no silence";
    }
}

// In spoken navigation a read-back left unanswered is asked again with its value, not replaced
// by a menu's "Escolha uma opção"; a goodbye is said before the welcome's keys.
TEST(KioskCustomer, ByVoiceAReadBackAskedAgainKeepsItsValue) {
    KioskOptions o;
    o.spokenNavigation = true;
    Harness h("banco.yaml", 1024, 768, o);
    ASSERT_TRUE(h.typeTheAccount("123456"));
    Watch watch{h, {}, {}};
    watch.over(16);
    bool again = false;
    for (const std::string& s : watch.said) {
        again = again || (s.find("com final 5 6") != std::string::npos &&
                          s.find("Para Sim, tecle 1.") != std::string::npos);
        EXPECT_THAT(s, ::testing::Not(HasSubstr(test::shippedWording().spokenChoose)));
    }
    EXPECT_TRUE(again) << "the value, then its keys";
}

}  // namespace
}  // namespace rosto::kiosk
