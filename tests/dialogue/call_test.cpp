// Calls to the terminal's systems and waits for its devices, with the demo data's answers and
// answers made up here: the request, the branches by outcome, the attendant while the host is
// asked, time running out, the customer giving up, and what a host may not do.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dialogue/dialogue_support.hpp"
#include "rosto/dialogue/engine.hpp"
#include "rosto/dialogue/session.hpp"
#include "support/scripted_host.hpp"
#include "support/wording.hpp"

namespace rosto::dialogue {
namespace {

using namespace std::chrono_literals;

using ::testing::HasSubstr;
using ::testing::Not;
using Kind = Event::Kind;

const char* kScript = R"(
start: inicio
data: dados.yaml
lists:
  lancamentos: { item: "{descricao}, {valor:money}", say_at_most: 2 }
nodes:
  inicio:
    say: "Olá!"
    options:
      - { key: 1, label: "Saldo", next: conta }
      - { key: 2, label: "Extrato", next: extrato }
      - { key: 3, label: "Cartão", next: cartao }
  conta:
    ask: { slot: conta, kind: digits, length: 6, secret: true }
    say: "Digite a conta."
    next: consulta
  consulta:
    say: "Vou consultar."
    call: { service: saldo, send: [conta], receive: [saldo], timeout_s: 5, idempotent: true }
    next: saldo
    on: { bloqueada: bloqueada, error: fora }
  saldo:
    say: "Saldo de {saldo:money} na conta {conta}."
    end: true
  bloqueada:
    say: "A conta está bloqueada."
    end: true
  fora:
    say: "O sistema está fora do ar."
    end: true
  extrato:
    say: "Vou buscar."
    call: { service: extrato, receive: [lancamentos] }
    next: lista
  lista:
    say: "São {lancamentos:count lançamento/lançamentos}: {lancamentos:list}."
    end: true
  cartao:
    say: "Insira o cartão."
    wait: { service: cartao_inserido, timeout_s: 30 }
    next: saldo_cartao
  saldo_cartao:
    say: "Cartão lido."
    end: true
)";

const char* kData = R"(
services:
  saldo:
    - { outcome: ok, values: { saldo: "1.234,56" } }
    - { outcome: bloqueada }
  extrato:
    - outcome: ok
      lists:
        lancamentos:
          - { descricao: "padaria", valor: "12,90" }
          - { descricao: "farmácia", valor: "32,15" }
          - { descricao: "luz", valor: "148,33" }
  cartao_inserido:
    - { outcome: ok, delay_s: 3 }
)";

struct CallTest : ::testing::Test {
    test::ScriptFixture fixture{kScript, kData};
    Engine engine{fixture.script(), test::shippedWording(), [] { return 9; }};
    core::Seconds now{10};

    Reply act(Kind kind, const std::string& value = "") {
        now += 1s;
        return engine.handle({kind, value}, now);
    }
    Reply toTheBalanceCall() {
        act(Kind::Arrive);
        act(Kind::Key, "1");
        return act(Kind::Input, "123456");
    }
    // The statement asked for and answered with three entries.
    std::optional<Reply> threeEntriesOfTheStatement() {
        act(Kind::Arrive);
        const Reply r = act(Kind::Key, "2");
        HostAnswer a;
        for (const auto& [d, v] :
             {std::pair{"padaria", "12,90"}, {"farmácia", "32,15"}, {"luz", "148,33"}}) {
            a.lists["lancamentos"].push_back({{"descricao", toSecret(d)}, {"valor", toSecret(v)}});
        }
        return engine.answered(r.call->id, a, now);
    }
    static HostAnswer ok(std::map<std::string, std::string> values) {
        HostAnswer a;
        for (const auto& [k, v] : values) {
            a.values[k] = toSecret(v);
        }
        return a;
    }
};

TEST_F(CallTest, TheRequestSendsTheScriptsSlotsAndKnowsASecretIsAmongThem) {
    const Reply r = toTheBalanceCall();
    EXPECT_EQ(r.screen, Reply::Screen::Waiting);
    EXPECT_EQ(r.say, "Vou consultar.");
    ASSERT_TRUE(r.call);
    EXPECT_EQ(r.call->service, "saldo");
    EXPECT_EQ(fromSecret(r.call->sent.at("conta")), "123456");
    EXPECT_TRUE(r.call->secret);
    EXPECT_TRUE(r.call->idempotent);
    EXPECT_EQ(r.call->timeout, 5s);
    EXPECT_EQ(engine.awaitedCall(), r.call->id);
}

TEST_F(CallTest, AnOkAnswersValuesFillTheNextNodesPlaceholders) {
    const Reply r = toTheBalanceCall();
    const auto next = engine.answered(r.call->id, ok({{"saldo", "87,40"}}), now + 0.3s);
    ASSERT_TRUE(next);
    EXPECT_EQ(next->say, "Saldo de R$ 87,40 na conta com final 5 6.");
    EXPECT_FALSE(engine.awaitedCall());
    EXPECT_FALSE(engine.answered(r.call->id, ok({{"saldo", "1"}}), now + 1s)) << "answered once";
}

TEST_F(CallTest, AnOutcomeGoesItsWayAndAnUnknownOneTheErrorWay) {
    Reply r = toTheBalanceCall();
    HostAnswer blocked;
    blocked.outcome = "bloqueada";
    EXPECT_EQ(engine.answered(r.call->id, blocked, now)->node, "bloqueada");

    r = toTheBalanceCall();
    HostAnswer odd;
    odd.outcome = "talvez";
    const auto e = engine.answered(r.call->id, odd, now);
    EXPECT_EQ(e->node, "fora");
    EXPECT_THAT(e->callProblem, HasSubstr("'talvez'"));
}

TEST_F(CallTest, AnOkAnswerWithoutWhatTheScriptReceivesIsAnError) {
    const Reply r = toTheBalanceCall();
    const auto e = engine.answered(r.call->id, ok({{"limite", "10"}}), now);
    EXPECT_EQ(e->node, "fora");
    EXPECT_THAT(e->callProblem, HasSubstr("lacks 'saldo'"));
}

TEST_F(CallTest, AHostCannotOverwriteWhatTheCustomerTyped) {
    const Reply r = toTheBalanceCall();
    const auto next = engine.answered(r.call->id, ok({{"saldo", "1"}, {"conta", "999999"}}), now);
    EXPECT_THAT(next->say, HasSubstr("na conta com final 5 6")) << "not 9 9";
}

TEST_F(CallTest, AValueTheScriptCannotWriteIsAContractErrorNamingItsField) {
    for (const char* money : {"1e+308", "abc", "-R$"}) {
        const Reply r = toTheBalanceCall();
        const auto e = engine.answered(r.call->id, ok({{"saldo", money}}), now);
        EXPECT_EQ(e->node, "fora") << money;
        EXPECT_THAT(e->callProblem, HasSubstr("values.saldo")) << money;
        EXPECT_THAT(e->callProblem, HasSubstr("cannot be written as money")) << money;
        EXPECT_THAT(e->say, Not(HasSubstr(money)));
    }
    act(Kind::Cancel);
    act(Kind::Arrive);
    act(Kind::Key, "2");
    HostAnswer list;
    list.lists["lancamentos"] = {{{"descricao", toSecret("luz")}, {"valor", toSecret("x")}}};
    const auto e = engine.answered(*engine.awaitedCall(), list, now);
    EXPECT_THAT(e->callProblem, HasSubstr("lists.lancamentos[0].valor 'x' cannot be written"));
}

TEST_F(CallTest, AHostsMessageThatHoldsWhatTheCustomerTypedIsNotPassedOn) {
    for (const char* message : {"the host: conta 123456 bloqueada", "the host: conta 123.456"}) {
        const Reply r = toTheBalanceCall();
        const auto e = engine.answered(r.call->id, hostError(message), now);
        EXPECT_EQ(e->node, "fora");
        EXPECT_EQ(e->callProblem.find("123"), std::string::npos) << e->callProblem;
        EXPECT_THAT(e->callProblem, HasSubstr("(the host's message held the customer's data)"));
    }
    const Reply r = toTheBalanceCall();
    const auto e = engine.answered(r.call->id, hostError("the host: sistema em manutenção"), now);
    EXPECT_EQ(e->callProblem, "the host: sistema em manutenção") << "the host's own words stay";
}

TEST_F(CallTest, ALongCallIsCoveredOnceAndTimesOutToTheErrorWay) {
    const Reply r = toTheBalanceCall();
    const core::Seconds started = now;
    EXPECT_EQ(engine.nextDeadline(), started + kCallWaitSay);
    EXPECT_FALSE(engine.tick(started + 0.5s));
    const auto wait = engine.tick(started + kCallWaitSay);
    ASSERT_TRUE(wait);
    EXPECT_EQ(wait->say, test::shippedWording().callWait);
    EXPECT_EQ(wait->screen, Reply::Screen::Waiting);
    EXPECT_FALSE(wait->call) << "the same call goes on";
    EXPECT_EQ(engine.nextDeadline(), started + 5s);
    const auto late = engine.tick(started + 5s);
    ASSERT_TRUE(late);
    EXPECT_EQ(late->node, "fora");
    EXPECT_TRUE(late->cancelCall);
    EXPECT_THAT(late->callProblem, HasSubstr("the host gave no answer to saldo in 5 s"));
    EXPECT_FALSE(engine.answered(r.call->id, ok({{"saldo", "1"}}), started + 6s)) << "too late";
}

TEST_F(CallTest, OnlyCancelarLeavesACallAndItForgetsTheCustomer) {
    const Reply r = toTheBalanceCall();
    EXPECT_TRUE(act(Kind::Key, "1").say.empty()) << "a key does nothing while the host is asked";
    EXPECT_EQ(engine.awaitedCall(), r.call->id);
    const Reply back = act(Kind::Cancel);
    EXPECT_TRUE(back.cancelCall);
    EXPECT_TRUE(back.slotsCleared);
    EXPECT_EQ(back.node, "inicio");
    EXPECT_TRUE(engine.slots().empty());
    EXPECT_FALSE(engine.answered(r.call->id, ok({{"saldo", "1"}}), now));
}

TEST_F(CallTest, WithoutAnErrorWayTheAttendantApologisesAndCallsAPerson) {
    act(Kind::Arrive);
    const Reply r = act(Kind::Key, "2");
    ASSERT_TRUE(r.call);
    const auto e = engine.answered(r.call->id, hostError("connection refused"), now);
    EXPECT_EQ(e->screen, Reply::Screen::Handoff);
    EXPECT_EQ(e->say, test::shippedWording().callFailed);
    EXPECT_TRUE(e->slotsCleared);
}

TEST_F(CallTest, AListIsSaidInPartAndShownInFullWithACountThatAgrees) {
    const auto list = threeEntriesOfTheStatement();
    ASSERT_TRUE(list);
    EXPECT_EQ(list->say,
              "São 3 lançamentos: padaria, R$ 12,90, e farmácia, R$ 32,15 e mais 1, na tela.");
    EXPECT_EQ(list->caption,
              "São 3 lançamentos: padaria, R$ 12,90, farmácia, R$ 32,15, e luz, R$ 148,33.");
    ASSERT_EQ(list->pieces.size(), 1u) << "where said and shown differ";
}

// A customer who cannot see the screen (spoken navigation) hears the whole list, never "na
// tela".
TEST_F(CallTest, AListIsSaidWholeToACustomerWhoCannotSeeIt) {
    engine.sayWholeLists(true);
    const auto list = threeEntriesOfTheStatement();
    ASSERT_TRUE(list);
    EXPECT_EQ(list->say,
              "São 3 lançamentos: padaria, R$ 12,90, farmácia, R$ 32,15, e luz, R$ 148,33.");
}

TEST_F(CallTest, AWaitRemindsTheCustomerWhatToDoUntilTheDeviceAnswers) {
    act(Kind::Arrive);
    const Reply r = act(Kind::Key, "3");
    ASSERT_TRUE(r.call);
    EXPECT_EQ(r.call->kind, Call::Kind::Wait);
    EXPECT_EQ(r.say, "Insira o cartão.");
    const core::Seconds started = now;
    const auto again = engine.tick(started + 12s);  // the script's default reprompt_s
    ASSERT_TRUE(again);
    EXPECT_EQ(again->say, "Insira o cartão.");
    EXPECT_EQ(engine.answered(r.call->id, HostAnswer{}, started + 13s)->node, "saldo_cartao");
}

TEST(DataHost, AnswersInTurnByWhenAndAfterTheirDelay) {
    test::ScriptFixture fixture{kScript, std::string(kData) + R"(
  extra:
    - { when: { conta: "000000" }, outcome: nao_encontrada }
    - { outcome: ok }
)"};
    core::Seconds clock{0};
    DataHost host(fixture.script(), [&] { return clock; });
    HostRequest balance;
    balance.service = "saldo";
    EXPECT_EQ(host.start(balance)->poll()->outcome, "ok");
    EXPECT_EQ(host.start(balance)->poll()->outcome, "bloqueada");
    EXPECT_EQ(fromSecret(host.start(balance)->poll()->values.at("saldo")), "1.234,56");
    HostRequest extra;
    extra.service = "extra";
    extra.sent["conta"] = toSecret("000000");
    EXPECT_EQ(host.start(extra)->poll()->outcome, "nao_encontrada");
    extra.sent["conta"] = toSecret("123456");
    EXPECT_EQ(host.start(extra)->poll()->outcome, "ok");
    HostRequest card;
    card.service = "cartao_inserido";
    const auto pending = host.start(card);
    clock = 2.9s;
    EXPECT_FALSE(pending->poll());
    clock = 3s;
    EXPECT_EQ(pending->poll()->outcome, "ok");
    EXPECT_FALSE(pending->poll()) << "given once";
    HostRequest unknown;
    unknown.service = "nenhum";
    EXPECT_EQ(host.start(unknown)->poll()->outcome, "unreachable");
}

TEST(DataHost, ASessionAnswersItsCallsFromTheDemoData) {
    test::ScriptFixture fixture{kScript, kData};
    Session session(fixture.script(), test::shippedWording(), [] { return 9; });
    session.begin();
    session.act("1");
    const auto r = session.act("123456");
    ASSERT_TRUE(r);
    ASSERT_EQ(session.steps().size(), 2u);
    EXPECT_EQ(session.steps()[0].node, "consulta");
    EXPECT_EQ(r->say, "Saldo de R$ 1.234,56 na conta com final 5 6.");
}

// A wait answered by the demo data after its delay: the session's own clock jumps to it (a
// replay stays exact and quick), and the answer comes through the same Host as on the kiosk.
TEST(DataHost, ASessionsClockJumpsToTheDemoAnswersDelay) {
    test::ScriptFixture fixture{kScript, kData};
    Session session(fixture.script(), test::shippedWording(), [] { return 9; });
    session.begin();
    const core::Seconds before = session.now();
    const auto r = session.act("3");  // "Insira o cartão": its device answers after 3 s
    ASSERT_TRUE(r);
    EXPECT_EQ(r->node, "saldo_cartao");
    EXPECT_DOUBLE_EQ((session.now() - before).count(), 2 + 3) << "the action's 2 s, the delay's 3";
}

std::string messagesOf(const std::string& yaml, const std::string& data = "") {
    return test::ScriptFixture(yaml, data).messages();
}

TEST(ScriptCheck, ACallIsCheckedAsAWayOnAndAgainstItsDemoAnswers) {
    const std::string head =
        "start: inicio\ndata: dados.yaml\nnodes:\n  inicio:\n    say: \"Olá\"\n";
    const std::string tail = "  fim:\n    say: \"Tchau\"\n    end: true\n";
    const std::string m =
        messagesOf(head +
                       "    call: { service: saldo, receive: [saldo] }\n"
                       "    options:\n      - { key: 1, label: \"X\", next: fim }\n"
                       "    on: { bloqueada: fimm }\n" +
                       tail,
                   "services:\n  saldo:\n    - { outcome: suspensa }\n");
    EXPECT_THAT(m, HasSubstr("roteiro.yaml:6:11: error: node 'inicio': a node that makes a call "
                             "goes on by its answer; it takes no options"));
    EXPECT_THAT(m, HasSubstr("roteiro.yaml:9:22: error: on: bloqueada: no node named 'fimm' — "
                             "did you mean fim?"));
    EXPECT_THAT(m, HasSubstr("dados.yaml:3:7: warning: the demo answer 'suspensa' of saldo has no "
                             "way in node 'inicio'"));
    EXPECT_THAT(messagesOf(head + "    next: fim\n    on: { ok: fim }\n" + tail),
                HasSubstr("roteiro.yaml:7:9: error: node 'inicio': on: branches by a call's "
                          "outcome; the node makes no call"));
    EXPECT_THAT(messagesOf(head + "    call: { service: saldo }\n    next: fim\n" + tail, "x: 1\n"),
                HasSubstr("warning: node 'inicio': the demo data (dados.yaml) has no answers for "
                          "'saldo'"));
}

// Issue 45, point 9: on: { ok: } beside next: — one of them was silently ignored.
TEST(ScriptCheck, AnOkWayBesideNextIsAnError) {
    const std::string script =
        "start: inicio\ndata: dados.yaml\nnodes:\n  inicio:\n    say: \"Olá\"\n"
        "    call: { service: saldo }\n"
        "    next: fim\n"
        "    on: { ok: outro }\n"
        "  outro:\n    say: \"Outro\"\n    end: true\n"
        "  fim:\n    say: \"Tchau\"\n    end: true\n";
    EXPECT_THAT(messagesOf(script, "services:\n  saldo:\n    - { outcome: ok }\n"),
                HasSubstr("roteiro.yaml:8:15: error: node 'inicio': on: ok and next both say "
                          "where an ok answer goes (next at line 7); keep one"));
}

// Issue 45, point 8: a demo answer slower than the call's timeout cannot be what the customer
// meets; the checker says so.
TEST(ScriptCheck, ADemoAnswerPastTheCallsTimeoutIsAWarning) {
    const std::string script =
        "start: inicio\ndata: dados.yaml\nnodes:\n  inicio:\n    say: \"Olá\"\n"
        "    wait: { service: leitor, timeout_s: 40 }\n"
        "    next: fim\n"
        "  fim:\n    say: \"Tchau\"\n    end: true\n";
    EXPECT_THAT(messagesOf(script, "services:\n  leitor:\n    - { outcome: ok, delay_s: 50 }\n"),
                HasSubstr("dados.yaml:3:7: warning: the demo answer 'ok' of leitor comes after 50 "
                          "s, past the timeout_s of node 'inicio' (40 s): the call is given up "
                          "before it"));
    EXPECT_THAT(messagesOf(script, "services:\n  leitor:\n    - { outcome: ok, delay_s: 30 }\n"),
                ::testing::Not(HasSubstr("past the timeout_s")));
    // with a timeout way, a late answer is how the demo tries it
    std::string timed = script;
    timed.replace(timed.find("    next: fim\n"), 14, "    next: fim\n    on: { timeout: fim }\n");
    EXPECT_THAT(messagesOf(timed, "services:\n  leitor:\n    - { outcome: ok, delay_s: 50 }\n"),
                ::testing::Not(HasSubstr("past the timeout_s")));
}

// Issue 45, point 12: a bad demo value is one problem, told once, at the first sentence that
// writes it.
TEST(ScriptCheck, ABadDemoValueIsToldOnceWhereverItIsWritten) {
    const std::string script =
        "start: inicio\ndata: dados.yaml\nnodes:\n  inicio:\n    say: \"Olá\"\n"
        "    call: { service: saldo, receive: [saldo] }\n"
        "    next: fim\n"
        "  fim:\n    say: \"Saldo {saldo:money}. De novo: {saldo:money}.\"\n    end: true\n";
    const std::string m =
        messagesOf(script, "services:\n  saldo:\n    - { outcome: ok, values: { saldo: abc } }\n");
    EXPECT_THAT(m, HasSubstr("roteiro.yaml:9:17: error: {saldo:money}: the demo answer of saldo at "
                             "line 3 gives 'abc'"));
    EXPECT_EQ(m.find("gives 'abc'"), m.rfind("gives 'abc'")) << m;
    // three items that lack the field their list's item names: one problem at the answer
    const std::string listed =
        "start: inicio\ndata: dados.yaml\nlists:\n  itens: { item: \"{data}, {valor:money}\" }\n"
        "nodes:\n  inicio:\n    say: \"Olá\"\n    call: { service: extrato, receive: [itens] }\n"
        "    next: fim\n  fim:\n    say: \"Foram: {itens:list}.\"\n    end: true\n";
    const std::string l =
        messagesOf(listed,
                   "services:\n  extrato:\n    - outcome: ok\n      lists:\n        itens:\n"
                   "          - { data: \"05/12\" }\n          - { data: \"28/11\" }\n"
                   "          - { data: \"02/11\" }\n");
    EXPECT_THAT(l, HasSubstr("an item of itens has no valor"));
    EXPECT_EQ(l.find("has no valor"), l.rfind("has no valor")) << l;
}

TEST(ScriptCheck, AListPlaceholderNeedsItsFormatAndACallThatReceivesIt) {
    const std::string script =
        "start: inicio\nnodes:\n  inicio:\n    say: \"Itens: {itens:list}.\"\n    end: true\n";
    EXPECT_THAT(messagesOf(script), HasSubstr("{itens:list}: the script's lists: has no 'itens'"));
    EXPECT_THAT(messagesOf("lists: { itens: { item: \"{nome}\" } }\n" + script),
                HasSubstr("{itens:list}: no call receives a list 'itens'"));
    EXPECT_THAT(messagesOf("start: inicio\nnodes:\n  inicio:\n    say: \"{n:count mala}\"\n"
                           "    end: true\n"),
                HasSubstr("count needs the noun, singular/plural: {n:count passagem/passagens}"));
}

TEST(ScriptCheck, AnAccentedNameIsRefusedWithItsUnaccentedSpelling) {
    EXPECT_THAT(messagesOf("start: inicio\nnodes:\n  inicio:\n    say: \"{preço:money}\"\n"
                           "    end: true\n"),
                HasSubstr("a name is unaccented lower-case letters a-z, digits and _ — write "
                          "{preco:money}"));
}

TEST(ScriptCheck, ARefusedDataValueSaysTheAcceptedForms) {
    EXPECT_THAT(messagesOf("start: inicio\ndata: dados.yaml\nnodes:\n  inicio:\n"
                           "    say: \"{hora:time}\"\n    end: true\n",
                           "hora: \"meio-dia\"\n"),
                HasSubstr("accepted: 14:30, 14h30, 8h or 22h45"));
}

TEST(SessionWithAHost, TheHostsAnswerIsWaitedForAndGoesItsWay) {
    test::ScriptFixture fixture{kScript, kData};
    test::ScriptedHost host("bloqueada", 3);
    Session session(
        fixture.script(), test::shippedWording(), [] { return 9; }, &host);
    session.begin();
    session.act("1");
    const std::optional<Reply> r = session.act("123456");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->node, "bloqueada") << "the demo data's first answer would have been ok";
    ASSERT_EQ(host.requests.size(), 1u);
    EXPECT_EQ(host.requests[0].service, "saldo");
    EXPECT_EQ(fromSecret(host.requests[0].sent.at("conta")), "123456");
    ASSERT_EQ(session.steps().size(), 2u);
    EXPECT_EQ(session.steps()[0].node, "consulta");
}

TEST(SessionWithAHost, AHostThatNeverAnswersIsGivenUpAfterTheCallsTimeout) {
    test::ScriptFixture fixture{kScript, kData};
    test::ScriptedHost host("ok", test::ScriptedHost::kNever);
    Session session(
        fixture.script(), test::shippedWording(), [] { return 9; }, &host);
    session.begin();
    session.act("1");
    const core::Seconds before = session.now();
    const std::optional<Reply> r = session.act("123456");  // 5 s of the wall clock
    ASSERT_TRUE(r);
    EXPECT_EQ(r->node, "fora");
    EXPECT_THAT(r->callProblem, HasSubstr("the host gave no answer to saldo in 5 s"));
    EXPECT_TRUE(host.cancelled);
    EXPECT_GE(session.now() - before, 5s);
}

}  // namespace
}  // namespace rosto::dialogue
