// The dialogue engine on a small script and a fake clock: what the attendant does next.

#include "rosto/dialogue/engine.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "dialogue/dialogue_support.hpp"
#include "support/wording.hpp"

namespace rosto::dialogue {
namespace {

using namespace std::chrono_literals;

using ::testing::HasSubstr;
using Kind = Event::Kind;

const char* kBank = R"(
service: Banco Teste
timeouts: { reprompt_s: 10, more_time_s: 30, reset_s: 60 }
data: dados.yaml
start: inicio
nodes:
  inicio:
    say: ["{saudacao}! Como posso ajudar?", "{saudacao} de novo! Como posso ajudar?"]
    options:
      - { key: 1, label: "Saldo", next: conta }
      - { key: 2, label: "Dia", next: dia }
      - { key: 9, label: "Atendente", next: atendente }
    noinput: ["Escolha uma opção.", "Toque em Atendente, se preferir."]
    nomatch: "Essa opção não existe."
    fail: atendente
  conta:
    ask: { slot: conta, kind: digits, length: 6, secret: true, confirm: true }
    say: "Digite a conta."
    nomatch: ["A conta tem seis dígitos.", "Confira o cartão."]
    next: saldo
  saldo:
    say: "O saldo da conta {conta} é de {saldo:money}."
    next: fim
  dia:
    ask: { slot: dia, kind: date }
    say: "Digite a data."
    timeouts: { reprompt_s: 5, more_time_s: 20, reset_s: 45 }
    next: data_lida
  data_lida:
    say: "Anotei {dia:date}."
    next: fim
  fim:
    end: true
    say: "Até logo!"
  atendente:
    handoff: true
    barge_in: false
    say: "Vou chamar um atendente."
)";

struct EngineTest : ::testing::Test {
    test::ScriptFixture fixture{kBank, "saldo: \"1234.56\"\n"};
    int hour = 9;
    Engine engine{fixture.script(), test::shippedWording(), [this] { return hour; }};
    core::Seconds now{100};

    Reply act(Kind kind, const std::string& value = "") {
        now += 1s;
        return engine.handle({kind, value}, now);
    }
};

TEST_F(EngineTest, GreetsByTheHourAndShowsTheMenu) {
    const Reply r = act(Kind::Arrive);
    EXPECT_EQ(r.node, "inicio");
    EXPECT_EQ(r.say, "Bom dia! Como posso ajudar?");
    EXPECT_EQ(r.screen, Reply::Screen::Menu);
    ASSERT_EQ(r.choices.size(), 3u);
    EXPECT_EQ(r.choices[0].key, "1");
    EXPECT_EQ(r.choices[0].label, "Saldo");
}

TEST_F(EngineTest, AlternativesAreSaidInTurn) {
    hour = 20;
    act(Kind::Arrive);
    EXPECT_EQ(act(Kind::Cancel).say, "Boa noite de novo! Como posso ajudar?");
    EXPECT_EQ(act(Kind::Cancel).say, "Boa noite! Como posso ajudar?");
}

TEST_F(EngineTest, SecretInputIsConfirmedByItsLastDigitsAndNeverShownInFull) {
    act(Kind::Arrive);
    const Reply ask = act(Kind::Key, "1");
    ASSERT_TRUE(ask.input);
    EXPECT_TRUE(ask.input->secret);
    EXPECT_EQ(ask.input->length, 6);
    const Reply confirm = act(Kind::Input, "123456");
    EXPECT_EQ(confirm.say, "Você digitou um número com final 5 6. Está correto?");
    EXPECT_EQ(confirm.caption, "Você digitou um número com final •••56. Está correto?");
    EXPECT_EQ(engine.slots().count("conta"), 0u) << "kept only once confirmed";
    const Reply saldo = act(Kind::Key, "1");
    EXPECT_EQ(saldo.say, "O saldo da conta com final 5 6 é de R$ 1.234,56. Até logo!");
    EXPECT_THAT(saldo.caption, HasSubstr("com final •••56"));
    EXPECT_EQ(saldo.caption.find("123456"), std::string::npos);
    EXPECT_EQ(saldo.say.find("123456"), std::string::npos);
    EXPECT_EQ((std::vector<std::string>{"saldo", "fim"}), saldo.entered);
    EXPECT_TRUE(saldo.slotsCleared);
    EXPECT_TRUE(engine.slots().empty());
    EXPECT_TRUE(engine.onWelcomeScreen());
}

// The word heard is the word lit: after a secret said one way and shown another, the words of
// the say map onto the same words of the caption, to the last.
TEST_F(EngineTest, EveryWordSaidMapsOntoTheSameWordShownAfterASecretAsBefore) {
    act(Kind::Arrive);
    act(Kind::Key, "1");
    const Reply confirm = act(Kind::Input, "123456");
    const Reply saldo = act(Kind::Key, "1");
    for (const Reply* r : {&confirm, &saldo}) {
        ASSERT_FALSE(r->pieces.empty()) << r->say;
        std::vector<std::pair<size_t, size_t>> words;
        for (size_t i = 0; i < r->say.size();) {
            const size_t end = std::min(r->say.find(' ', i), r->say.size());
            words.emplace_back(i, end - i);
            i = end + 1;
        }
        for (const auto& [offset, length] : words) {
            const std::string word = r->say.substr(offset, length);
            const auto [at, shown] = captionSpanOf(*r, offset, length);
            if (word == "5" || word == "6" || word == "6.") {
                EXPECT_EQ(r->caption.substr(at, shown), "•••56") << word;
            } else {
                EXPECT_EQ(r->caption.substr(at, shown), word) << r->say;
            }
        }
    }
    const auto [last, length] =
        captionSpanOf(saldo, saldo.say.rfind(' ') + 1, saldo.say.size() - saldo.say.rfind(' ') - 1);
    EXPECT_EQ(last + length, saldo.caption.size()) << "the last word lit is the caption's last";
}

TEST(Engine, ASmallRangeIsOfferedAsButtonsALargerOneIsTyped) {
    Ask bags;
    bags.kind = InputKind::Digits;
    bags.min = 0;
    bags.max = 3;
    EXPECT_TRUE(answeredByButtons(bags));
    Ask passengers = bags;
    passengers.min = 1;
    passengers.max = 9;
    EXPECT_FALSE(answeredByButtons(passengers)) << "nine values: the keypad";
    Ask amount = bags;
    amount.min = 20;
    amount.max = 25;
    EXPECT_FALSE(answeredByButtons(amount)) << "two digits each: the keypad";
    Ask open = bags;
    open.max.reset();
    EXPECT_FALSE(answeredByButtons(open));

    test::ScriptFixture fixture(R"(
service: Teste
start: malas
nodes:
  malas:
    ask: { slot: malas, kind: digits, min: 0, max: 3 }
    say: "Quantas malas?"
    next: fim
  fim:
    end: true
    say: "Anotei {malas} malas."
)");
    Engine engine(fixture.script(), test::shippedWording(), [] { return 9; });
    const Reply ask = engine.handle({Kind::Arrive, ""}, 1s);
    ASSERT_EQ(ask.choices.size(), 4u);
    EXPECT_EQ(ask.choices[0].key, "0");
    EXPECT_EQ(ask.choices[3].label, "3");
    EXPECT_TRUE(ask.input) << "still a question: its answer fills the slot";
    EXPECT_EQ(engine.handle({Kind::Key, "2"}, 2s).say, "Anotei 2 malas.");
}

TEST(Engine, WhatAnEntryExpectsIsSaidInTheCustomersWords) {
    const Wording& w = test::shippedWording();
    EXPECT_EQ(expectationOf({InputKind::Digits, 6, true, {}, {}}, w), "6 números");
    EXPECT_EQ(expectationOf({InputKind::Digits, 0, false, 1, 9}, w), "Um número de 1 a 9");
    EXPECT_EQ(expectationOf({InputKind::Cpf, 0, true, {}, {}}, w), "Os 11 números do CPF");
    EXPECT_EQ(expectationOf({InputKind::Code, 6, false, {}, {}}, w), "6 letras ou números");
    EXPECT_EQ(placesOf({InputKind::Cpf, 0, true, {}, {}}), 11);
    EXPECT_EQ(placesOf({InputKind::Date, 0, false, {}, {}}), 8);
    EXPECT_EQ(placesOf({InputKind::Digits, 0, false, 20, 1000}), 0);
}

TEST_F(EngineTest, ANoToTheReadBackAsksAgain) {
    act(Kind::Arrive);
    act(Kind::Key, "1");
    act(Kind::Input, "123456");
    const Reply again = act(Kind::Key, "2");
    EXPECT_EQ(again.say, "Digite a conta.");
    EXPECT_TRUE(engine.slots().empty());
    act(Kind::Input, "654321");
    act(Kind::Key, "1");
    EXPECT_TRUE(engine.onWelcomeScreen());
}

TEST_F(EngineTest, NoMatchEscalatesThenTakesTheFallback) {
    act(Kind::Arrive);
    EXPECT_EQ(act(Kind::Key, "7").say, "Essa opção não existe.");
    const Reply fallback = act(Kind::Key, "7");
    EXPECT_EQ(fallback.node, "atendente");
    EXPECT_EQ(fallback.screen, Reply::Screen::Handoff);
}

TEST_F(EngineTest, InputIsValidatedByKind) {
    act(Kind::Arrive);
    act(Kind::Key, "2");
    EXPECT_EQ(act(Kind::Input, "31022026").node, "dia");  // no 31 February: asked again
    EXPECT_EQ(engine.slots().count("dia"), 0u);
    const Reply read = act(Kind::Input, "13/12/2026");
    EXPECT_EQ(read.say, "Anotei 13/12/2026. Até logo!");
}

TEST_F(EngineTest, DigitsOfTheWrongLengthAreNoMatch) {
    act(Kind::Arrive);
    act(Kind::Key, "1");
    EXPECT_EQ(act(Kind::Input, "12345").say, "A conta tem seis dígitos.");
    EXPECT_EQ(act(Kind::Input, "12a456").say, "Confira o cartão.");
}

TEST_F(EngineTest, SilenceRepromptsEscalatingThenAsksForMoreTimeThenResets) {
    act(Kind::Arrive);
    const core::Seconds start = now;
    EXPECT_EQ(engine.nextDeadline(), start + 10s);
    EXPECT_FALSE(engine.tick(start + 9.9s));
    EXPECT_EQ(engine.tick(start + 10s)->say, "Escolha uma opção.");
    EXPECT_EQ(engine.tick(start + 20s)->say, "Toque em Atendente, se preferir.");
    const Reply more = *engine.tick(start + 30s);
    EXPECT_EQ(more.say, "Precisa de mais tempo?");
    ASSERT_EQ(more.choices.size(), 2u);
    EXPECT_EQ(more.choices[0].label, "Sim");
    EXPECT_EQ(engine.nextDeadline(), start + 60s) << "30 s to answer, no re-prompt meanwhile";
    EXPECT_FALSE(engine.tick(start + 45s));
    const Reply reset = *engine.tick(start + 60s);
    EXPECT_EQ(reset.screen, Reply::Screen::Welcome);
    EXPECT_TRUE(reset.slotsCleared);
    EXPECT_TRUE(engine.onWelcomeScreen());
    EXPECT_FALSE(engine.nextDeadline());
}

// A customer who types is not silent: each key starts their time to answer again, and with
// part of the answer typed a pause brings one "Continue digitando…" (the question kept on the
// screen), then "Precisa de mais tempo?", then the start: never a re-prompt as if nothing had
// come, never the hand-off.
TEST_F(EngineTest, TypingIsActivityAndAPartAnswerIsNeverTakenForSilence) {
    act(Kind::Arrive);
    act(Kind::Key, "1");
    ASSERT_EQ(engine.currentNode(), "conta");
    const core::Seconds asked = now;
    engine.activity(asked + 8s, true);  // "4 8 2" typed, a key every few seconds
    EXPECT_FALSE(engine.tick(asked + 10s)) << "the re-prompt time runs from the last key";
    EXPECT_EQ(engine.nextDeadline(), asked + 18s);
    const Reply pause = *engine.tick(asked + 18s);
    EXPECT_EQ(pause.say, test::shippedWording().keepTyping);
    EXPECT_EQ(pause.node, "conta");
    ASSERT_TRUE(pause.input) << "the entry stays, with what was typed";
    EXPECT_EQ(engine.nextDeadline(), asked + 38s) << "said once in a pause";
    const Reply more = *engine.tick(asked + 38s);
    EXPECT_EQ(more.say, "Precisa de mais tempo?");
    const Reply reset = *engine.tick(asked + 68s);
    EXPECT_TRUE(engine.onWelcomeScreen());
    EXPECT_TRUE(reset.slotsCleared);
    EXPECT_NE(reset.screen, Reply::Screen::Handoff);
}

// Silence after the last noinput prompt asks for more time; the node's fail (here the hand-off
// to staff) follows wrong answers only: a slow reader, or nobody there, calls no one.
TEST(EngineSilence, TheLastRepromptLeadsToMoreTimeAndWrongAnswersToTheFail) {
    test::ScriptFixture fixture{R"(
start: inicio
timeouts: { reprompt_s: 5, more_time_s: 30, reset_s: 60 }
nodes:
  inicio:
    say: "Como posso ajudar?"
    options:
      - { key: 1, label: "Saldo", next: fim }
    noinput: ["Escolha uma opção.", "Toque em Saldo."]
    nomatch: ["Essa opção não existe.", "Tecle 1."]
    fail: atendente
  fim:
    say: "Até logo!"
    end: true
  atendente:
    say: "Vou chamar um atendente."
    handoff: true
)"};
    Engine engine{fixture.script(), test::shippedWording(), [] { return 9; }};
    engine.handle({Kind::Arrive, ""}, 0s);
    EXPECT_EQ(engine.tick(5s)->say, "Escolha uma opção.");
    EXPECT_EQ(engine.tick(10s)->say, "Toque em Saldo.");
    const Reply third = *engine.tick(15s);
    EXPECT_EQ(third.say, "Precisa de mais tempo?") << "not the fail";
    EXPECT_NE(third.screen, Reply::Screen::Handoff);
    EXPECT_EQ(engine.handle({Kind::Key, "1"}, 16s).node, "inicio") << "Sim: the question again";
    engine.handle({Kind::Key, "7"}, 17s);
    engine.handle({Kind::Key, "8"}, 18s);
    EXPECT_EQ(engine.handle({Kind::Key, "9"}, 19s).node, "atendente") << "wrong answers still do";
}

const char* kBackAndForth = R"(
start: inicio
data: dados.yaml
nodes:
  inicio:
    say: "Olá!"
    options:
      - { key: 1, label: "Pagar", next: tipo }
  tipo:
    say: "Que conta?"
    options:
      - { key: 1, label: "Luz", next: valor, set: { tipo: luz } }
      - { key: 2, label: "Água", next: valor, set: { tipo: agua } }
  valor:
    say: "De quanto?"
    options:
      - { key: 1, label: "Tudo", next: pagar }
  pagar:
    say: "Pagando."
    call: { service: pagar, send: [tipo] }
    next: pago
  pago:
    say: "Pago. Mais alguma coisa?"
    options:
      - { key: 1, label: "Não", next: fim }
  fim:
    end: true
    say: "Até logo!"
)";

// Voltar asks the question before again, step by step to the first; never behind what the
// host has done (a payment made is not undone by going back to its questions).
TEST(EngineBack, GoesToTheQuestionBeforeButNeverBehindACall) {
    test::ScriptFixture fixture{kBackAndForth, "services:\n  pagar:\n    - { outcome: ok }\n"};
    Engine engine{fixture.script(), test::shippedWording(), [] { return 9; }};
    core::Seconds now{10};
    const auto act = [&](Kind kind, const std::string& value = "") {
        now += 1s;
        return engine.handle({kind, value}, now);
    };
    EXPECT_FALSE(act(Kind::Arrive).previous) << "nothing before the first question";
    const Reply tipo = act(Kind::Key, "1");
    EXPECT_TRUE(tipo.previous);
    EXPECT_TRUE(tipo.wayBack);
    const Reply valor = act(Kind::Key, "2");
    ASSERT_EQ(valor.node, "valor");
    EXPECT_TRUE(valor.previous);
    EXPECT_EQ(act(Kind::Back).node, "tipo");
    EXPECT_EQ(act(Kind::Back).node, "inicio");
    const Reply stays = act(Kind::Back);
    EXPECT_EQ(stays.node, "inicio") << "the first question stays";
    EXPECT_EQ(stays.say, "") << "and is not said again";
    act(Kind::Key, "1");
    act(Kind::Key, "1");
    const Reply call = act(Kind::Key, "1");
    ASSERT_TRUE(call.call);
    const auto pago = engine.answered(call.call->id, HostAnswer{}, now);
    ASSERT_TRUE(pago);
    ASSERT_EQ(pago->node, "pago");
    EXPECT_FALSE(pago->previous) << "Voltar greyed after the host acted";
    EXPECT_EQ(act(Kind::Back).node, "pago");
}

const char* kTakenTimes = R"(
start: inicio
nodes:
  inicio:
    say: "Que horas?"
    options:
      - { key: 1, label: "8h", next: ocupado, set: { hora: "08:00" } }
      - { key: 2, label: "9h", next: fim, set: { hora: "09:00" } }
  ocupado:
    say: "Esse horário acabou de ser ocupado."
    taken: [hora]
    next: inicio
  fim:
    end: true
    say: "Até logo!"
)";

// A time taken meanwhile is shown greyed and cannot be chosen again by its key; the next
// customer has every time again.
TEST(EngineTaken, AnOptionTakenThisSessionIsGreyedAndRefused) {
    test::ScriptFixture fixture{kTakenTimes};
    Engine engine{fixture.script(), test::shippedWording(), [] { return 9; }};
    core::Seconds now{10};
    const auto act = [&](Kind kind, const std::string& value = "") {
        now += 1s;
        return engine.handle({kind, value}, now);
    };
    ASSERT_TRUE(act(Kind::Arrive).choices.at(0).available);
    const Reply again = act(Kind::Key, "1");
    ASSERT_EQ(again.node, "inicio");
    EXPECT_THAT(again.say, HasSubstr("acabou de ser ocupado"));
    EXPECT_FALSE(again.choices.at(0).available) << "8h taken";
    EXPECT_TRUE(again.choices.at(1).available);
    const Reply refused = act(Kind::Key, "1");
    EXPECT_EQ(refused.node, "inicio");
    EXPECT_EQ(refused.said, Reply::Said::Again) << "a greyed option's key is no answer";
    EXPECT_THAT(refused.say, ::testing::Not(HasSubstr("acabou de ser ocupado")));
    act(Kind::Cancel);
    act(Kind::Key, "2");  // the goodbye
    ASSERT_TRUE(engine.onWelcomeScreen());
    EXPECT_TRUE(act(Kind::Arrive).choices.at(0).available) << "the next customer's 8h";
}

// A customer told "Aguarde aqui" waits for the person called: reassured every more_time_s,
// the hand-off screen kept for handoff_s (default 300 s), not the minute of an unanswered
// question.
TEST_F(EngineTest, TheHandOffWaitsForThePersonCalledAndSaysSo) {
    act(Kind::Arrive);
    const Reply handoff = act(Kind::Key, "9");
    ASSERT_EQ(handoff.screen, Reply::Screen::Handoff);
    const core::Seconds at = now;
    EXPECT_EQ(engine.nextDeadline(), at + 30s);
    const Reply still = *engine.tick(at + 30s);
    EXPECT_EQ(still.say, test::shippedWording().handoffWaiting);
    EXPECT_EQ(still.screen, Reply::Screen::Handoff);
    EXPECT_FALSE(still.slotsCleared);
    EXPECT_EQ(engine.tick(at + 60s)->say, test::shippedWording().handoffWaiting);
    EXPECT_FALSE(engine.onWelcomeScreen()) << "a minute on, still waiting";
    for (core::Seconds t = at + 90s; t < at + 300s; t += 30s) {
        ASSERT_EQ(engine.tick(t)->screen, Reply::Screen::Handoff);
    }
    EXPECT_TRUE(engine.tick(at + 300s)->slotsCleared);
    EXPECT_TRUE(engine.onWelcomeScreen());
}

// The time to answer runs from the end of the question's speech; a re-prompt's own speech
// delays the next re-prompt but not the "more time" question, which counts from the customer's
// last action.
TEST_F(EngineTest, TimersStartWhenThePromptHasBeenSpoken) {
    act(Kind::Arrive);
    const core::Seconds start = now;
    engine.promptHeard(start, start + 8s);  // an 8-second greeting
    EXPECT_EQ(engine.nextDeadline(), start + 18s);
    EXPECT_FALSE(engine.tick(start + 17.9s));
    ASSERT_TRUE(engine.tick(start + 18s));
    engine.promptHeard(start + 18s, start + 20s);
    EXPECT_EQ(engine.nextDeadline(), start + 30s) << "the next re-prompt 10 s after this one";
    ASSERT_TRUE(engine.tick(start + 30s));
    engine.promptHeard(start + 30s, start + 32s);
    EXPECT_EQ(engine.nextDeadline(), start + 38s) << "more time: 30 s after the greeting ended";
    engine.promptHeard(start, start + 100s);  // a stale report changes nothing
    EXPECT_EQ(engine.nextDeadline(), start + 38s);
}

TEST_F(EngineTest, ANodesOwnTimeoutsOverrideTheScripts) {
    act(Kind::Arrive);
    act(Kind::Key, "2");
    EXPECT_EQ(engine.nextDeadline(), now + 5s);
    EXPECT_EQ(engine.tick(now + 5s)->say, "Digite a data.")
        << "no noinput prompt: the question again";
    EXPECT_EQ(engine.tick(now + 20s)->say, "Precisa de mais tempo?");
    EXPECT_TRUE(engine.tick(now + 45s)->slotsCleared);
}

TEST_F(EngineTest, MoreTimeYesGoesBackToTheQuestionWithFreshTimers) {
    act(Kind::Arrive);
    act(Kind::Key, "1");
    engine.tick(now + 30s);
    now += 35s;
    const Reply back = engine.handle({Kind::Key, "1"}, now);
    EXPECT_EQ(back.node, "conta");
    EXPECT_EQ(back.say, "Digite a conta.");
    EXPECT_EQ(engine.nextDeadline(), now + 10s);
}

TEST_F(EngineTest, MoreTimeNoSaysGoodbyeAndClearsEverything) {
    act(Kind::Arrive);
    act(Kind::Key, "1");
    act(Kind::Input, "123456");
    engine.tick(now + 30s);
    const Reply bye = engine.handle({Kind::Key, "2"}, now + 31s);
    EXPECT_EQ(bye.say, "Obrigada pela visita. Até logo!");
    EXPECT_TRUE(engine.onWelcomeScreen());
    EXPECT_TRUE(engine.slots().empty());
}

// The next customer finds nothing of the last one: after a reset, slots are empty and a new
// question is asked from the start.
TEST_F(EngineTest, ResetClearsEverySlot) {
    act(Kind::Arrive);
    act(Kind::Key, "2");
    act(Kind::Input, "13122026");
    EXPECT_TRUE(engine.onWelcomeScreen());  // data_lida → fim
    act(Kind::Arrive);
    act(Kind::Key, "1");
    act(Kind::Input, "123456");
    engine.tick(now + 60s);
    EXPECT_TRUE(engine.slots().empty());
    EXPECT_EQ(act(Kind::Arrive).node, "inicio");
}

TEST_F(EngineTest, CancelGoesBackToTheStartWithSlotsCleared) {
    act(Kind::Arrive);
    act(Kind::Key, "1");
    const Reply r = act(Kind::Cancel);
    EXPECT_EQ(r.node, "inicio");
    EXPECT_TRUE(r.slotsCleared);
}

TEST_F(EngineTest, BargeInStopsSpeechUnlessTheNodeForbidsIt) {
    act(Kind::Arrive);
    const Reply stop = act(Kind::BargeIn);
    EXPECT_TRUE(stop.stopSpeech);
    EXPECT_EQ(stop.node, "inicio") << "no change of node";
    act(Kind::Key, "9");
    EXPECT_FALSE(act(Kind::BargeIn).stopSpeech) << "atendente has barge_in: false";
}

TEST_F(EngineTest, HandoffWaitsForAPersonThenResets) {
    act(Kind::Arrive);
    act(Kind::Key, "9");
    EXPECT_EQ(act(Kind::Key, "1").node, "atendente");  // someone is there: timers restart
    EXPECT_EQ(engine.nextDeadline(), now + 30s) << "reassured while the person comes";
    for (core::Seconds t = now + 30s; t < now + 300s; t += 30s) {
        ASSERT_FALSE(engine.tick(t)->slotsCleared);
    }
    EXPECT_TRUE(engine.tick(now + 300s)->slotsCleared) << "handoff_s after the last key";
}

TEST_F(EngineTest, RepeatSaysTheLastReplyAgain) {
    act(Kind::Arrive);
    const Reply first = act(Kind::Key, "1");
    EXPECT_EQ(act(Kind::Repeat).say, first.say);
}

// After a goodbye that read values back, the next person at the welcome screen who presses
// Repetir hears the invitation, never the last customer's words; a touch on the goodbye goes
// straight to the welcome screen.
TEST_F(EngineTest, RepeatOnTheWelcomeScreenSaysTheInvitationNotTheLastCustomersWords) {
    act(Kind::Arrive);
    act(Kind::Key, "1");
    act(Kind::Input, "123456");
    const Reply goodbye = act(Kind::Key, "1");
    ASSERT_THAT(goodbye.say, HasSubstr("com final 5 6"));
    ASSERT_TRUE(engine.onWelcomeScreen());
    const Reply again = act(Kind::Repeat);
    EXPECT_EQ(again.screen, Reply::Screen::Welcome);
    EXPECT_EQ(again.say, "Toque na tela para começar");
    EXPECT_EQ(again.caption, "Toque na tela para começar");
    EXPECT_FALSE(again.personal);
    const Reply touched = act(Kind::BargeIn);
    EXPECT_EQ(touched.screen, Reply::Screen::Welcome);
    EXPECT_TRUE(touched.stopSpeech);
    EXPECT_TRUE(touched.say.empty());
    EXPECT_EQ(touched.caption.find("5"), std::string::npos) << touched.caption;
}

// What carries something of the customer is marked, so that the kiosk forgets it with them.
TEST_F(EngineTest, RepliesThatCarryTheCustomersValuesAreMarkedPersonal) {
    EXPECT_FALSE(act(Kind::Arrive).personal);
    EXPECT_FALSE(act(Kind::Key, "1").personal);
    EXPECT_TRUE(act(Kind::Input, "123456").personal) << "the read-back";
    EXPECT_TRUE(act(Kind::Key, "1").personal) << "the balance of the account 'com final 5 6'";
    EXPECT_FALSE(act(Kind::Arrive).personal);
}

// The person who comes at a hand-off asks again; the terminal keeps nothing once it is called.
TEST(Engine, AHandOffForgetsTheCustomersValues) {
    test::ScriptFixture fixture(R"(
start: conta
nodes:
  conta:
    ask: { slot: conta, kind: digits, length: 6 }
    say: "Digite a conta."
    next: atendente
  atendente: { handoff: true, say: "A conta {conta} será atendida por um colega." }
)");
    Engine engine(fixture.script(), test::shippedWording(), [] { return 9; });
    engine.handle({Kind::Arrive, ""}, 1s);
    const Reply handoff = engine.handle({Kind::Input, "907531"}, 2s);
    EXPECT_EQ(handoff.screen, Reply::Screen::Handoff);
    EXPECT_THAT(handoff.say, HasSubstr("907531")) << "said once, as the node asks";
    EXPECT_TRUE(handoff.slotsCleared);
    EXPECT_TRUE(engine.slots().empty());
}

// Two characters of a short secret would give it away: nothing of it is said or shown.
TEST(Engine, AShortSecretIsNeverHintedAt) {
    test::ScriptFixture fixture(R"(
start: pin
nodes:
  pin:
    ask: { slot: pin, kind: digits, length: 4, secret: true, confirm: true }
    say: "Digite a senha."
    next: fim
  fim: { end: true, say: "Senha {pin} anotada." }
)");
    Engine engine(fixture.script(), test::shippedWording(), [] { return 9; });
    engine.handle({Kind::Arrive, ""}, 1s);
    const Reply confirm = engine.handle({Kind::Input, "4821"}, 2s);
    EXPECT_EQ(confirm.say, "Você digitou um número sigiloso. Está correto?");
    EXPECT_EQ(confirm.caption, "Você digitou um número •••. Está correto?");
    const Reply end = engine.handle({Kind::Key, "1"}, 3s);
    EXPECT_EQ(end.say, "Senha sigiloso anotada.");
    EXPECT_EQ(end.caption.find("21"), std::string::npos);
}

// Thousands of random customers never crash the engine nor take it to a node that does not
// exist; the welcome screen always has no slot.
TEST_F(EngineTest, RandomEventsNeverLeaveTheScript) {
    std::mt19937 random(20261213);
    const std::vector<std::string> values = {
        "1", "2", "3", "9", "0", "123456", "13122026", "", "abc", "99999999999999999999999", "sim"};
    std::set<std::string> names;
    for (const auto& n : fixture.script().nodes) {
        names.insert(n.name);
    }
    for (int i = 0; i < 20000; ++i) {
        const auto kind = static_cast<Kind>(random() % 6);
        const Reply r = random() % 5 == 0 ? engine.tick(now += 7s).value_or(Reply{})
                                          : act(kind, values[random() % values.size()]);
        if (engine.onWelcomeScreen()) {
            ASSERT_TRUE(engine.slots().empty());
        } else {
            ASSERT_TRUE(names.count(engine.currentNode())) << engine.currentNode();
        }
        for (const auto& entered : r.entered) {
            ASSERT_TRUE(names.count(entered)) << entered;
        }
        ASSERT_EQ(r.say.find("123456"), std::string::npos) << "a secret said in full";
        ASSERT_EQ(r.caption.find("123456"), std::string::npos) << "a secret shown in full";
    }
}

// The validator refuses a circle of message nodes; should an unvalidated script reach the engine
// with one, the reply still comes, after a bounded number of them.
TEST(Engine, ACircleOfMessagesInAnUnvalidatedScriptEndsAfterABoundedNumberOfHops) {
    Script script;
    script.start = "um";
    for (const auto& [name, next] : {std::pair{"um", "dois"}, std::pair{"dois", "um"}}) {
        Node node;
        node.name = name;
        node.say.alternatives = {std::string("Mensagem ") + name + "."};
        node.say.at = {Position{}};
        node.next = next;
        script.nodes.push_back(node);
    }
    ASSERT_FALSE(validate(script).empty()) << "the validator should refuse this script";
    Engine engine(script, test::shippedWording(), [] { return 9; });
    const Reply r = engine.handle({Kind::Arrive, ""}, 1s);
    // the engine's bound: 32 messages said on the way, then the node reached is presented
    EXPECT_EQ(r.entered.size(), 33u);
    EXPECT_THAT(r.say, HasSubstr("Mensagem um. Mensagem dois."));
    EXPECT_LT(r.say.size(), 33u * 20);
}

}  // namespace
}  // namespace rosto::dialogue
