// The host API's messages: what the kiosk sends conforms to the request schema, and what a
// host answers is checked before the dialogue sees it.

#include "rosto/host/host_protocol.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/json_schema.hpp"

namespace rosto::host {
namespace {

using ::testing::HasSubstr;

dialogue::HostRequest balanceRequest() {
    dialogue::HostRequest r;
    r.id = 7;
    r.session = 3;
    r.service = "saldo";
    r.sent["conta"] = dialogue::toSecret("123456");
    r.timeout = core::Seconds(8);
    return r;
}

TEST(HostProtocol, TheRequestConformsToItsSchemaAndReadsBack) {
    const std::string body =
        dialogue::fromSecret(requestJson(balanceRequest(), {"atm-03", "99-3"}));
    EXPECT_EQ(test::schemaProblems("request", body), "");
    std::string problem;
    const auto back = requestFromJson(body, problem);
    ASSERT_TRUE(back) << problem;
    EXPECT_EQ(back->request.service, "saldo");
    EXPECT_EQ(back->caller.terminal, "atm-03");
    EXPECT_EQ(back->caller.session, "99-3");
    EXPECT_EQ(dialogue::fromSecret(back->request.sent.at("conta")), "123456");
    EXPECT_EQ(back->request.id, 7u);
}

TEST(HostProtocol, ASlotWithQuotesAndControlsIsWrittenAsJson) {
    dialogue::HostRequest r = balanceRequest();
    r.sent["nome"] = dialogue::toSecret("a\"b\\c\nd\x01é");
    const std::string body = dialogue::fromSecret(requestJson(r, {"atm-03", "99-3"}));
    EXPECT_EQ(test::schemaProblems("request", body), "") << body;
    std::string problem;
    const auto back = requestFromJson(body, problem);
    ASSERT_TRUE(back) << problem << " " << body;
    // read back as the reference host reads it: the controls cleaned away, the rest exact
    EXPECT_EQ(dialogue::fromSecret(back->request.sent.at("nome")), "a\"b\\cdé");
    EXPECT_EQ(dialogue::fromSecret(back->request.sent.at("conta")), "123456");
    EXPECT_EQ(back->caller.terminal, "atm-03");
}

TEST(HostProtocol, TheSchemaItselfRefusesWhatItShould) {
    // the checker can fail: a request without its service does not conform
    EXPECT_THAT(test::schemaProblems("request", R"({"version":1})"), HasSubstr("required"));
    EXPECT_THAT(test::schemaProblems("response", R"({"outcome":"Não"})"), HasSubstr("match"));
}

TEST(HostProtocol, AnAnswerWithValuesAndListsIsReadAndWrittenTheSameWay) {
    const std::string body = R"({"outcome":"ok","values":{"saldo":"1234.56","limite":500},)"
                             R"("lists":{"lancamentos":[{"data":"2026-12-01","valor":"87.40"}]}})";
    EXPECT_EQ(test::schemaProblems("response", body), "");
    const dialogue::HostAnswer a = answerFromJson(body);
    EXPECT_EQ(a.outcome, "ok");
    EXPECT_EQ(dialogue::fromSecret(a.values.at("limite")), "500");
    ASSERT_EQ(a.lists.at("lancamentos").size(), 1u);
    EXPECT_EQ(test::schemaProblems("response", answerJson(a)), "");
    EXPECT_EQ(answerFromJson(answerJson(a)).lists.at("lancamentos").size(), 1u);
}

TEST(HostProtocol, WhatAHostMayNotAnswerIsAnErrorSayingWhy) {
    const std::pair<std::string, std::string> bad[] = {
        {"not json", "not a JSON object"},
        {"[1,2]", "not a JSON object"},
        {R"({"values":{}})", "no outcome"},
        {R"({"outcome":"OK!"})", "an outcome that is not a name"},
        {R"({"outcome":"OK"})", "its outcome in capitals: outcomes are lower case (\"ok\")"},
        {R"({"outcome":"ok","extra":1})", "a field the contract does not know"},
        {R"({"outcome":"ok","values":{"Saldo":"1"}})", "not a-z"},
        {R"({"outcome":"ok","values":{"saldo":{"a":1}}})", "not text or a number"},
        {R"({"outcome":"ok","values":{"saldo":")" + std::string(201, 'x') + R"("}})",
         "longer than 200"},
        {R"({"outcome":"ok","lists":{"itens":{"a":1}}})", "at most 50 items"},
        {R"({"outcome":"ok","lists":{"itens":[1]}})", "is not an object"},
    };
    for (const auto& [body, why] : bad) {
        const dialogue::HostAnswer a = answerFromJson(body);
        EXPECT_EQ(a.outcome, "invalid") << body;
        EXPECT_THAT(a.problem, HasSubstr(why)) << body;
        EXPECT_NE(test::schemaProblems("response", body), "") << "the schema agrees: " << body;
    }
    std::string many = R"({"outcome":"ok","lists":{"itens":[)";
    for (int i = 0; i < 51; ++i) {
        many += std::string(i ? "," : "") + R"({"a":"b"})";
    }
    EXPECT_THAT(answerFromJson(many + "]}}").problem, HasSubstr("at most 50 items"));
    EXPECT_THAT(answerFromJson(std::string(kMaxResponseBytes + 1, ' ')).problem,
                HasSubstr("larger than 1 MB"));
    EXPECT_THAT(answerFromJson(R"({"outcome":"error","message":"saldo indisponível"})").problem,
                HasSubstr("saldo indisponível"));
}

TEST(HostProtocol, TextAHostSendsIsCleanedBeforeAnyoneSeesIt) {
    const dialogue::HostAnswer a = answerFromJson(
        R"({"outcome":"ok","values":{"nome":"pad\u0000aria","aviso":"\u001b[31mvermelho",)"
        R"("virado":"abc\u202edef","oculto":"a\u200bb\ufeffc","acento":"Conceição"}})");
    ASSERT_EQ(a.outcome, "ok") << a.problem;
    EXPECT_EQ(dialogue::fromSecret(a.values.at("nome")), "padaria");
    EXPECT_EQ(dialogue::fromSecret(a.values.at("aviso")), "[31mvermelho");
    EXPECT_EQ(dialogue::fromSecret(a.values.at("virado")), "abcdef");
    EXPECT_EQ(dialogue::fromSecret(a.values.at("oculto")), "abc");
    EXPECT_EQ(dialogue::fromSecret(a.values.at("acento")), "Conceição");
}

TEST(HostProtocol, ANumberOutOfRangeIsAContractErrorNamingItsField) {
    for (const char* number : {"18446744073709551615", "12345678901234567890",
                               "-9223372036854775808", "1e+308", "1000000000000000"}) {
        const dialogue::HostAnswer a =
            answerFromJson(std::string(R"({"outcome":"ok","values":{"saldo":)") + number + "}}");
        EXPECT_EQ(a.outcome, "invalid") << number;
        EXPECT_THAT(a.problem, HasSubstr("values.saldo is a number out of range")) << number;
    }
    const dialogue::HostAnswer big =
        answerFromJson(R"({"outcome":"ok","values":{"saldo":999999999999999,"taxa":-2.5}})");
    ASSERT_EQ(big.outcome, "ok") << big.problem;
    EXPECT_EQ(dialogue::fromSecret(big.values.at("saldo")), "999999999999999");
    EXPECT_EQ(dialogue::fromSecret(big.values.at("taxa")), "-2.5");
}

TEST(HostProtocol, TheHostsMessageIsOneLineWithoutEscapes) {
    const dialogue::HostAnswer a = answerFromJson(
        R"({"outcome":"error","message":"bloqueada\n rosto: kiosk: FORGED \u001b[31mRED\u202e"})");
    EXPECT_EQ(a.problem.find('\n'), std::string::npos) << a.problem;
    EXPECT_EQ(a.problem.find('\x1b'), std::string::npos) << a.problem;
    EXPECT_EQ(a.problem.find("\u202e"), std::string::npos) << "written out as \\u202e";
    EXPECT_THAT(a.problem, HasSubstr("bloqueada\\x0a rosto: kiosk: FORGED \\x1b[31mRED\\u202e"));
}

}  // namespace
}  // namespace rosto::host
