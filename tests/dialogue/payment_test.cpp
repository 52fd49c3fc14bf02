// Calls that move money (issue 45): a cancel the script says where it may happen and the host
// hears, failures told apart, values with every outcome, a value the host returns kept secret,
// and every answer checked against what the script will say of it before any of it is used.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dialogue/dialogue_support.hpp"
#include "rosto/dialogue/engine.hpp"
#include "rosto/dialogue/reply.hpp"
#include "rosto/dialogue/session.hpp"
#include "support/wording.hpp"

namespace rosto::dialogue {
namespace {

using namespace std::chrono_literals;

using ::testing::HasSubstr;
using ::testing::Not;
using Kind = Event::Kind;

// What the check says of `script` with its first `from` written `to`.
std::string messagesEdited(std::string script, const std::string& from, const std::string& to) {
    script.replace(script.find(from), from.size(), to);
    return test::ScriptFixture(script).messages();
}

const char* kTopUp = R"(
start: inicio
lists:
  recargas: { item: "{data}, {valor:money}" }
nodes:
  inicio:
    say: "Olá!"
    options:
      - { key: 1, label: "Recarregar", next: cartao }
      - { key: 2, label: "Últimas recargas", next: consulta }
  cartao:
    say: "Aproxime o cartão do leitor."
    wait: { service: leitor, receive: [numero_cartao, creditos], secret: [numero_cartao], timeout_s: 20 }
    next: lido
    on: { cancelled: cancelado, timeout: sem_cartao }
  lido:
    say: "Cartão {numero_cartao}. Você ainda pode recarregar {creditos:count vez/vezes}."
    next: credito
  credito:
    say: "Estou creditando o seu cartão."
    call: { service: creditar, send: [numero_cartao], cancel: false, timeout_s: 30 }
    next: feito
    on:
      falha_credito: { next: falhou, receive: [protocolo] }
      error: estorno
  consulta:
    say: "Vou buscar."
    call: { service: recargas, receive: [recargas], idempotent: true }
    next: lista
  lista:
    say: "As últimas foram: {recargas:list}."
    end: true
  feito:
    say: "Pronto."
    end: true
  falhou:
    say: "Não foi possível. Protocolo {protocolo}."
    end: true
  estorno:
    say: "O pagamento será estornado."
    end: true
  cancelado:
    say: "Recarga cancelada. Nada foi cobrado."
    end: true
  sem_cartao:
    say: "Não li nenhum cartão."
    end: true
)";

struct Payment : ::testing::Test {
    test::ScriptFixture fixture{kTopUp};
    Engine engine{fixture.script(), test::shippedWording(), [] { return 9; }};
    core::Seconds now{10};

    Reply act(Kind kind, const std::string& value = "") {
        now += 1s;
        return engine.handle({kind, value}, now);
    }
    static HostAnswer answer(const std::string& outcome,
                             std::map<std::string, std::string> values = {}) {
        HostAnswer a;
        a.outcome = outcome;
        for (const auto& [k, v] : values) {
            a.values[k] = toSecret(v);
        }
        return a;
    }
    // The card read: the reply of the credit call.
    Reply toTheCredit() {
        act(Kind::Arrive);
        const Reply wait = act(Kind::Key, "1");
        const auto read = engine.answered(
            wait.call->id, answer("ok", {{"numero_cartao", "1234567845"}, {"creditos", "3"}}), now);
        EXPECT_TRUE(read && read->call) << "the card read, the credit asked";
        return read ? *read : Reply{};
    }
    Reply toTheList() {
        act(Kind::Arrive);
        return act(Kind::Key, "2");
    }
};

TEST_F(Payment, ACallThatCommitsMoneyCannotBeCancelledAndSaysWhy) {
    const Reply credit = toTheCredit();
    EXPECT_FALSE(credit.cancellable) << "Cancelar is shown greyed";
    EXPECT_THAT(credit.caption, HasSubstr(test::shippedWording().callNoCancel));
    const Reply pressed = act(Kind::Cancel);
    EXPECT_FALSE(pressed.cancelCall) << "the host finishes what it began";
    EXPECT_EQ(pressed.say, test::shippedWording().callNoCancel);
    EXPECT_EQ(pressed.screen, Reply::Screen::Waiting);
    EXPECT_EQ(engine.awaitedCall(), credit.call->id);
    const auto done = engine.answered(credit.call->id, answer("ok"), now);
    ASSERT_TRUE(done);
    EXPECT_EQ(done->node, "feito");
}

TEST_F(Payment, ACancelGoesWhereTheScriptSaysAndGivesTheCallUp) {
    act(Kind::Arrive);
    const Reply wait = act(Kind::Key, "1");
    EXPECT_TRUE(wait.cancellable);
    const Reply cancelled = act(Kind::Cancel);
    EXPECT_EQ(cancelled.node, "cancelado");
    EXPECT_TRUE(cancelled.cancelCall) << "the kiosk tells the host";
    EXPECT_EQ(cancelled.say, "Recarga cancelada. Nada foi cobrado.");
    EXPECT_FALSE(engine.answered(wait.call->id, answer("ok"), now)) << "a late answer is dropped";
}

TEST_F(Payment, NoAnswerInTimeIsTheTimeoutWayAndTheLogSaysWhoGaveNone) {
    act(Kind::Arrive);
    const Reply wait = act(Kind::Key, "1");
    std::optional<Reply> r;
    for (core::Seconds t = now; t <= now + 21s && !(r && r->node != "cartao"); t += 1s) {
        r = engine.tick(t);
    }
    ASSERT_TRUE(r);
    EXPECT_EQ(r->node, "sem_cartao");
    EXPECT_EQ(r->callProblem, "the device (leitor) gave no answer in 20 s");
}

TEST_F(Payment, FailuresAreToldApartAndAMoneyCallsUnknownStateGoesToAPerson) {
    // no connection: nothing was done, and the script's error way may say so
    Reply credit = toTheCredit();
    auto r = engine.answered(credit.call->id, hostUnreachable("connection refused"), now);
    EXPECT_EQ(r->node, "estorno");
    // an answer that breaks the contract after the card may have been credited: not the
    // refund's words, a person
    credit = toTheCredit();
    r = engine.answered(credit.call->id, answer("talvez"), now);
    EXPECT_EQ(r->screen, Reply::Screen::Handoff);
    EXPECT_THAT(r->callProblem, HasSubstr("(its ways: ok, error and falha_credito)"));
    EXPECT_THAT(r->callProblem, HasSubstr("'creditar' may have acted: an attendant is called"));
    act(Kind::Cancel);  // the hand-off's Voltar ao início
    credit = toTheCredit();
    r = engine.answered(credit.call->id, hostError("no answer", kOutcomeTimeout), now);
    EXPECT_EQ(r->screen, Reply::Screen::Handoff);
}

TEST_F(Payment, AnOutcomeBringsTheValuesItsWaySays) {
    const Reply credit = toTheCredit();
    const auto r =
        engine.answered(credit.call->id, answer("falha_credito", {{"protocolo", "77120"}}), now);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->say, "Não foi possível. Protocolo 77120.");
    const Reply again = toTheCredit();
    const auto lacking = engine.answered(again.call->id, answer("falha_credito"), now);
    EXPECT_EQ(lacking->screen, Reply::Screen::Handoff);
    EXPECT_THAT(lacking->callProblem, HasSubstr("falha_credito answer to 'creditar' lacks "
                                                "'protocolo'"));
}

TEST_F(Payment, AValueTheHostMarksSecretIsMaskedAsATypedSecretIs) {
    act(Kind::Arrive);
    const Reply wait = act(Kind::Key, "1");
    const auto read = engine.answered(
        wait.call->id, answer("ok", {{"numero_cartao", "1234567845"}, {"creditos", "3"}}), now);
    ASSERT_TRUE(read);
    EXPECT_THAT(read->say, HasSubstr("Cartão com final 4 5."));
    EXPECT_THAT(read->caption, HasSubstr("Cartão com final •••45."));
    EXPECT_THAT(read->say + read->caption, Not(HasSubstr("12345678")));
    EXPECT_THAT(read->say, HasSubstr("recarregar 3 vezes"));
    // a host's message that repeats it is kept out of the journal
    const auto e = engine.answered(read->call->id, hostError("cartão 1234567845 recusado"), now);
    EXPECT_THAT(e->callProblem, Not(HasSubstr("1234567845")));
}

// Issue 45, point 3: each hostile answer is refused before a word of it is said.
TEST_F(Payment, AnAnswerThatCannotBeSaidAsTheScriptSaysItIsRefused) {
    act(Kind::Arrive);
    const Reply wait = act(Kind::Key, "1");
    const auto words = engine.answered(
        wait.call->id, answer("ok", {{"numero_cartao", "1234567845"}, {"creditos", "três"}}), now);
    EXPECT_EQ(words->screen, Reply::Screen::Handoff) << "no error way: the attendant's";
    EXPECT_THAT(words->callProblem, HasSubstr("values.creditos 'três' cannot be written as count"));

    const auto listed = [&](HostAnswer a) {
        act(Kind::Cancel);  // from the hand-off or the goodbye, back to the start
        const Reply r = toTheList();
        EXPECT_TRUE(r.call);
        return r.call ? *engine.answered(r.call->id, a, now) : Reply{};
    };
    HostAnswer noValue;
    noValue.lists["recargas"] = {{{"data", toSecret("05/12")}}};
    EXPECT_THAT(listed(noValue).callProblem, HasSubstr("lists.recargas[0] has no 'valor'"));
    EXPECT_THAT(listed(answer("ok", {{"recargas", "x"}})).callProblem,
                HasSubstr("'recargas' is a value where the script says a list"));
    HostAnswer empty;
    empty.lists["recargas"] = {};
    const Reply none = listed(empty);
    EXPECT_EQ(none.node, "lista");
    EXPECT_EQ(none.say, "As últimas foram: nenhum.") << "never \"foram: .\"";
}

const char* kAmount = R"(
start: inicio
nodes:
  inicio:
    say: "Quanto?"
    options:
      - { key: 1, label: "R$ 20,00", set: { valor: "20,00" }, next: pagar }
      - { key: 2, label: "Outro valor", next: outro }
  outro:
    ask: { slot: valor, kind: money, min: "4,40", max: "200", confirm: true }
    say: "Digite o valor."
    nomatch: "De R$ 4,40 a R$ 200,00."
    next: pagar
  pagar:
    say: "Pagando {valor:money}."
    call: { service: pagamento, send: [valor], cancel: false }
    next: fim
  fim:
    say: "Pago."
    end: true
)";

// Issue 45, point 5: an amount typed and one chosen by a button reach the host in one form.
TEST(Money, TypedOrChosenItReachesTheHostAsOneDecimalAndIsReadBackInReais) {
    test::ScriptFixture fixture(kAmount);
    Engine engine(fixture.script(), test::shippedWording(), [] { return 9; });
    core::Seconds now{1};
    const auto act = [&](Kind kind, const std::string& value = "") {
        now += 1s;
        return engine.handle({kind, value}, now);
    };
    act(Kind::Arrive);
    Reply r = act(Kind::Key, "1");
    ASSERT_TRUE(r.call);
    EXPECT_EQ(fromSecret(r.call->sent.at("valor")), "20.00") << "the button's \"20,00\"";
    EXPECT_THAT(r.say, HasSubstr("Pagando R$ 20,00."));
    act(Kind::Cancel);  // greyed: nothing
    engine.answered(r.call->id, HostAnswer{}, now);
    act(Kind::Arrive);
    r = act(Kind::Key, "2");
    ASSERT_TRUE(r.input);
    EXPECT_EQ(expectationOf(*r.input, test::shippedWording()), "Um valor de R$ 4,40 a R$ 200,00");
    EXPECT_EQ(act(Kind::Input, "400").said, Reply::Said::Again) << "R$ 4,00: under the minimum";
    const Reply readBack = act(Kind::Input, "3000");
    EXPECT_EQ(readBack.say, "Você digitou R$ 30,00. Está correto?") << "said \"trinta reais\"";
    r = act(Kind::Key, "1");
    ASSERT_TRUE(r.call);
    EXPECT_EQ(fromSecret(r.call->sent.at("valor")), "30.00");
}

TEST(Money, BoundsAreAmountsAndANumbersBoundsWholeNumbers) {
    const std::string s = kAmount;
    const auto edited = [&](const std::string& from, const std::string& to) {
        return messagesEdited(s, from, to);
    };
    EXPECT_THAT(edited("min: \"4,40\"", "min: \"quatro\""),
                HasSubstr("min: expected an amount in reais, e.g. \"4,40\""));
    EXPECT_THAT(edited("kind: money, min: \"4,40\"", "kind: digits, min: 4.40"),
                HasSubstr("min: expected a whole number (an amount in reais with cents is kind: "
                          "money)"));
    EXPECT_THAT(edited("set: { valor: \"20,00\" }", "set: { valor: \"vinte\" }"),
                HasSubstr("the option sets 'valor' to 'vinte', which a money question asks"));
    EXPECT_EQ(test::ScriptFixture(s).messages(), "");
}

const char* kByType = R"(
start: inicio
nodes:
  inicio:
    say: "Aproxime o cartão."
    wait: { service: leitor, receive: [tipo] }
    next: lido
  lido:
    say: "Cartão lido."
    switch: { on: tipo, cases: { estudante: estudante, idoso: idoso }, default: comum }
  estudante:
    say: "Meia tarifa."
    end: true
  idoso:
    say: "Gratuidade."
    end: true
  comum:
    say: "Tarifa comum."
    end: true
)";

// Issue 45, point 4: a branch on a value the host returned, any other value to the default.
TEST(Switch, GoesByTheValueAndAnyOtherToTheDefault) {
    test::ScriptFixture fixture(kByType);
    Engine engine(fixture.script(), test::shippedWording(), [] { return 9; });
    core::Seconds now{1};
    for (const auto& [tipo, said] : {std::pair{"estudante", "Cartão lido. Meia tarifa."},
                                     {"idoso", "Cartão lido. Gratuidade."},
                                     {"turista", "Cartão lido. Tarifa comum."}}) {
        now += 10s;
        const Reply wait = engine.handle({Kind::Arrive, ""}, now);
        ASSERT_TRUE(wait.call);
        HostAnswer a;
        a.values["tipo"] = toSecret(tipo);
        const auto r = engine.answered(wait.call->id, a, now);
        ASSERT_TRUE(r);
        EXPECT_EQ(r->say, said) << tipo;
    }
}

TEST(Switch, IsCheckedLikeEveryOtherWay) {
    const std::string s = kByType;
    const auto edited = [&](const std::string& from, const std::string& to) {
        return messagesEdited(s, from, to);
    };
    EXPECT_EQ(test::ScriptFixture(s).messages(), "");
    EXPECT_THAT(edited(", default: comum", ""), HasSubstr("switch: needs default"));
    EXPECT_THAT(edited("idoso: idoso", "idoso: idosos"),
                HasSubstr("switch: idoso: no node named 'idosos' — did you mean idoso?"));
    EXPECT_THAT(edited("on: tipo", "on: tipos"),
                HasSubstr("switch: no slot, no data value and no call's receive is named "
                          "'tipos'"));
    EXPECT_THAT(edited("    switch:", "    next: comum\n    switch:"),
                HasSubstr("a switch goes on by a value; the node takes no options, ask, call, "
                          "next"));
    // a slot only options set: a case none of them sets is never met
    const std::string chosen = R"(
start: inicio
nodes:
  inicio:
    say: "Qual?"
    options:
      - { key: 1, label: "Estudante", set: { tipo: estudante }, next: lido }
      - { key: 2, label: "Comum", set: { tipo: comum }, next: lido }
  lido:
    say: "Certo."
    switch: { on: tipo, cases: { estudante: fim, idoso: fim }, default: fim }
  fim:
    say: "Tchau."
    end: true
)";
    EXPECT_THAT(test::ScriptFixture(chosen).messages(),
                HasSubstr("warning: switch: case 'idoso' is never met: no option sets 'tipo' to "
                          "it"));
}

// Issue 45, point 8: the text runner keeps the hand-off screen as the kiosk does.
TEST(SessionAtTheHandOff, ZeroGoesBackToTheStartAndOtherDigitsKeepTheScreen) {
    test::ScriptFixture fixture(kTopUp);
    Session session(fixture.script(), test::shippedWording(), [] { return 9; });
    session.begin();
    session.act("1");  // the card reader: no answer in the demo-less fixture, the attendant
    ASSERT_EQ(session.last().screen, Reply::Screen::Handoff);
    EXPECT_FALSE(session.act("5")) << "the person called is on the way";
    EXPECT_EQ(session.last().screen, Reply::Screen::Handoff);
    const auto waiting = session.act("timeout");
    ASSERT_TRUE(waiting) << "the hand-off's own reassurance";
    EXPECT_EQ(waiting->screen, Reply::Screen::Handoff);
    const auto back = session.act("0");
    ASSERT_TRUE(back);
    EXPECT_EQ(back->node, "inicio") << "Voltar ao início";
}

TEST(PaymentCheck, TheNewWaysAreCheckedWhereTheyAreWritten) {
    const std::string s = kTopUp;
    const auto edited = [&](const std::string& from, const std::string& to) {
        return messagesEdited(s, from, to);
    };
    EXPECT_THAT(edited("timeout_s: 20 }", "timeout_s: 20, cancel: false }"),
                HasSubstr("node 'cartao': on: cancelled is never taken: the call says cancel: "
                          "false"));
    EXPECT_THAT(edited("secret: [numero_cartao]", "secret: [numero]"),
                HasSubstr("secret: 'numero' is not received"));
    EXPECT_THAT(edited("on: { cancelled: cancelado,",
                       "on: { timeout: { next: sem_cartao, "
                       "receive: [x] }, cancelled: cancelado,"),
                HasSubstr("on: timeout brings nothing"));
    EXPECT_THAT(test::ScriptFixture(s).messages(),
                HasSubstr("warning: node 'credito': 'creditar' changes something (it is not "
                          "idempotent)"));
    EXPECT_THAT(edited("error: estorno", "error: estorno\n      invalid: estorno"),
                Not(HasSubstr("changes something")));
    EXPECT_THAT(edited("falha_credito: { next: falhou, receive: [protocolo] }",
                       "falha_credito: { receive: [protocolo] }"),
                HasSubstr("on: falha_credito: needs next"));
    EXPECT_THAT(edited("Protocolo {protocolo}", "Protocolo {protocolo} {outro}"),
                HasSubstr("no slot, no data value and no call's receive is named 'outro'"));
}

}  // namespace
}  // namespace rosto::dialogue
