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
    r.timeoutS = 8;
    return r;
}

TEST(HostProtocol, TheRequestConformsToItsSchemaAndReadsBack) {
    const std::string body = requestJson(balanceRequest(), {"atm-03", "99-3"});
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
        {R"({"outcome":"OK!"})", "no outcome"},
        {R"({"outcome":"ok","values":{"Saldo":"1"}})", "not a-z"},
        {R"({"outcome":"ok","values":{"saldo":{"a":1}}})", "not text or a number"},
        {R"({"outcome":"ok","values":{"saldo":")" + std::string(201, 'x') + R"("}})",
         "longer than 200"},
        {R"({"outcome":"ok","lists":{"itens":{"a":1}}})", "at most 50 items"},
        {R"({"outcome":"ok","lists":{"itens":[1]}})", "is not an object"},
    };
    for (const auto& [body, why] : bad) {
        const dialogue::HostAnswer a = answerFromJson(body);
        EXPECT_EQ(a.outcome, "error") << body;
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

}  // namespace
}  // namespace rosto::host
