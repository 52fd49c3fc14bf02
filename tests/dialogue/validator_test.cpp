// The script checker: one small broken script per kind of mistake, each message with its line
// and column; every problem of a file reported at once.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dialogue/dialogue_support.hpp"

namespace rosto::dialogue {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// A correct script to break one line at a time.
std::string base(const std::string& inicio = "", const std::string& more = "") {
    return "start: inicio\n"
           "nodes:\n"
           "  inicio:\n"
           "    say: \"Olá!\"\n" +
           (inicio.empty() ? std::string("    options:\n"
                                         "      - { key: 1, label: \"Saldo\", next: fim }\n")
                           : inicio) +
           "  fim:\n"
           "    end: true\n"
           "    say: \"Até logo!\"\n" +
           more;
}

std::string messagesOf(const std::string& yaml, const std::string& data = "") {
    return test::ScriptFixture(yaml, data).messages();
}

TEST(ScriptCheck, TheBaseScriptIsClean) {
    EXPECT_EQ(messagesOf(base()), "");
}

TEST(ScriptCheck, YamlSyntaxErrorsHaveTheirPosition) {
    EXPECT_THAT(messagesOf("start: inicio\nnodes:\n  inicio: { say: \"Olá\"\n"),
                HasSubstr("roteiro.yaml:4:1: error: YAML syntax:"));
}

TEST(ScriptCheck, UnknownKeysSuggestTheNearestOne) {
    EXPECT_THAT(messagesOf(base("    optons:\n      - { key: 1, label: \"Saldo\", next: fim }\n")),
                HasSubstr("roteiro.yaml:5:5: error: unknown key 'optons' — did you mean options?"));
    EXPECT_THAT(messagesOf("strat: inicio\n" + base()),
                HasSubstr("roteiro.yaml:1:1: error: unknown key 'strat' — did you mean start?"));
}

TEST(ScriptCheck, NextToAnUnknownNode) {
    EXPECT_THAT(
        messagesOf(base("    options:\n      - { key: 1, label: \"Saldo\", next: fin }\n")),
        HasSubstr("roteiro.yaml:6:41: error: next: no node named 'fin' — did you mean fim?"));
}

TEST(ScriptCheck, UnreachableNodes) {
    EXPECT_THAT(messagesOf(base("", "  perdido:\n    say: \"Ninguém me vê.\"\n    next: fim\n")),
                HasSubstr("roteiro.yaml:10:3: error: node 'perdido' cannot be reached from the "
                          "start ('inicio')"));
}

TEST(ScriptCheck, NodesWithNoWayOut) {
    EXPECT_THAT(messagesOf(base("    next: parado\n", "  parado:\n    say: \"E agora?\"\n")),
                HasSubstr("roteiro.yaml:9:3: error: node 'parado': has no way out"));
    EXPECT_THAT(messagesOf(base("    ask: { slot: conta, kind: digits }\n")),
                HasSubstr("node 'inicio': asks for input but has no next"));
}

TEST(ScriptCheck, DuplicateKeysAndLabelsAndTooManyOptions) {
    const std::string menu =
        "    options:\n"
        "      - { key: 1, label: \"Saldo\", next: fim }\n"
        "      - { key: 1, label: \"Extrato\", next: fim }\n"
        "      - { key: 2, label: \"Saldo\", next: fim }\n";
    const std::string m = messagesOf(base(menu));
    EXPECT_THAT(m, HasSubstr("roteiro.yaml:7:9: error: node 'inicio': key 1 is given to two "
                             "options (first at line 6)"));
    EXPECT_THAT(m, HasSubstr("roteiro.yaml:8:9: error: node 'inicio': two options are labelled "
                             "'Saldo'"));
    std::string nine = "    options:\n";
    for (int k = 0; k < 9; ++k) {
        nine += "      - { key: " + std::to_string(k) + ", label: \"Opção " + std::to_string(k) +
                "\", next: fim }\n";
    }
    EXPECT_THAT(messagesOf(base(nine)),
                HasSubstr("roteiro.yaml:14:9: error: node 'inicio': 9 options, more than the 8"));
    EXPECT_THAT(
        messagesOf(base("    options:\n      - { key: 12, label: \"X\", next: fim }\n")),
        HasSubstr("roteiro.yaml:6:16: error: key: expected one keypad digit 0-9, found '12'"));
}

TEST(ScriptCheck, EmptySpeech) {
    EXPECT_THAT(messagesOf("start: inicio\nnodes:\n  inicio:\n    say: \"  \"\n    end: true\n"),
                HasSubstr("roteiro.yaml:4:10: error: node 'inicio': empty speech"));
    EXPECT_THAT(messagesOf("start: inicio\nnodes:\n  inicio:\n    end: true\n"),
                HasSubstr("roteiro.yaml:3:3: error: node 'inicio': says nothing"));
}

TEST(ScriptCheck, PlaceholdersMustNameASlotFilledOnEveryPathOrAValue) {
    const std::string script =
        "start: inicio\n"
        "data: dados.yaml\n"
        "nodes:\n"
        "  inicio:\n"
        "    say: \"Olá!\"\n"
        "    options:\n"
        "      - { key: 1, label: \"Conta\", next: conta }\n"
        "      - { key: 2, label: \"Direto\", next: saldo }\n"
        "  conta:\n"
        "    ask: { slot: conta, kind: digits, length: 6 }\n"
        "    say: \"Digite a conta.\"\n"
        "    next: saldo\n"
        "  saldo:\n"
        "    say: \"Conta {conta}, saldo {saldo:money}, limite {limte}.\"\n"
        "    end: true\n";
    const std::string m = messagesOf(script, "saldo: \"10.50\"\nlimite: \"100\"\n");
    EXPECT_THAT(m, HasSubstr("roteiro.yaml:14:10: error: {conta}: the slot 'conta' is not filled "
                             "on every path to node 'saldo'"));
    EXPECT_THAT(m, HasSubstr("roteiro.yaml:14:10: error: {limte}: no slot and no data value is "
                             "named 'limte'"));
    EXPECT_THAT(m, Not(HasSubstr("{saldo:money}")));
}

TEST(ScriptCheck, FormatsMustFitTheValue) {
    const std::string script =
        "start: inicio\n"
        "data: dados.yaml\n"
        "nodes:\n"
        "  inicio:\n"
        "    say: \"{dia:money} e {saldo:money} às {hora:time}\"\n"
        "    ask: { slot: dia, kind: date }\n"
        "    next: fim\n"
        "  fim:\n"
        "    end: true\n"
        "    say: \"{dia:money}\"\n";
    const std::string m = messagesOf(script, "saldo: \"dez reais\"\nhora: \"25:00\"\n");
    EXPECT_THAT(m, HasSubstr("roteiro.yaml:5:10: error: {saldo:money}: the data value 'dez reais' "
                             "cannot be written as money"));
    EXPECT_THAT(m, HasSubstr("{hora:time}: the data value '25:00' cannot be written as time"));
    EXPECT_THAT(m, HasSubstr("roteiro.yaml:10:10: error: {dia:money}: the slot 'dia' holds date "
                             "input, which cannot be written as money"));
    EXPECT_THAT(messagesOf("start: inicio\nnodes:\n  inicio:\n    say: \"{x:moeda}\"\n"
                           "    end: true\n"),
                HasSubstr("roteiro.yaml:4:10: error: node 'inicio': '{x:moeda}': unknown format "
                          "'moeda'"));
}

TEST(ScriptCheck, WrongTypes) {
    EXPECT_THAT(messagesOf("timeouts: { reprompt_s: doze }\n" + base()),
                HasSubstr("roteiro.yaml:1:25: error: reprompt_s: expected a number from 3 to 3600, "
                          "found 'doze'"));
    EXPECT_THAT(messagesOf(base("    options: \"Saldo\"\n")),
                HasSubstr("roteiro.yaml:5:14: error: options: expected a list"));
    EXPECT_THAT(messagesOf(base("    barge_in: talvez\n    next: fim\n")),
                HasSubstr("barge_in: expected true or false, found 'talvez'"));
}

TEST(ScriptCheck, TheDataFileMustExistAndBeValid) {
    EXPECT_THAT(messagesOf("data: nada.yaml\n" + base()),
                HasSubstr("roteiro.yaml:1:7: error: data: cannot open file"));
    EXPECT_THAT(messagesOf("data: dados.yaml\n" + base(), "saldo: [1, 2]\n"),
                HasSubstr("dados.yaml:1:1: error: expected 'name: value' with a plain value"));
}

TEST(ScriptCheck, TimeoutsLeaveTwentySecondsToAnswer) {
    EXPECT_THAT(messagesOf("timeouts: { reprompt_s: 10, more_time_s: 30, reset_s: 45 }\n" + base()),
                HasSubstr("reset_s must come at least 20 s after more_time_s"));
}

TEST(ScriptCheck, LongLabelsAreAWarningNotAnError) {
    const test::ScriptFixture f(
        base("    options:\n      - { key: 1, label: \"Consultar o saldo da conta corrente\", "
             "next: fim }\n"));
    EXPECT_TRUE(f.result.ok());
    EXPECT_THAT(f.messages(), HasSubstr("roteiro.yaml:6:9: warning: node 'inicio': the label "
                                        "'Consultar o saldo da conta corrente' has 35 characters"));
}

TEST(ScriptCheck, EveryProblemOfAFileIsReportedAtOnce) {
    const std::string script =
        "start: inicio\n"
        "nodes:\n"
        "  inicio:\n"
        "    say: \"Olá {nome}!\"\n"
        "    optons: []\n"
        "    next: fin\n";
    const test::ScriptFixture f(script);
    EXPECT_FALSE(f.result.ok());
    const std::string m = f.messages();
    EXPECT_THAT(m, HasSubstr("roteiro.yaml:4:10: error: {nome}: no slot and no data value"));
    EXPECT_THAT(m, HasSubstr("roteiro.yaml:5:5: error: unknown key 'optons'"));
    EXPECT_THAT(m, HasSubstr("roteiro.yaml:6:11: error: next: no node named 'fin'"));
}

}  // namespace
}  // namespace rosto::dialogue
