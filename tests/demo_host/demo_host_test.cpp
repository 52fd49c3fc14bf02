// The reference host serves the shipped scripts' demo data: every answer it gives conforms to
// the response schema, and a request that is not one is refused with 400.

#include "rosto/demo_host/demo_host.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "rosto/dialogue/host.hpp"
#include "rosto/host/host_protocol.hpp"
#include "rosto/host/http_host.hpp"
#include "support/json_schema.hpp"

namespace rosto::demo_host {
namespace {

using ::testing::HasSubstr;

const std::string kScripts = std::string(ROSTO_SOURCE_CONFIG_DIR) + "/scripts/";

TEST(DemoHost, EveryAnswerOfTheShippedDataConformsToTheSchema) {
    for (const char* name : {"banco.yaml", "aeroporto.yaml", "clinica.yaml"}) {
        const dialogue::LoadResult r = dialogue::loadScript(kScripts + name);
        ASSERT_TRUE(r.ok()) << name;
        dialogue::DemoAnswers answers(*r.script);
        size_t checked = 0;
        for (const auto& [service, list] : r.script->demoAnswers) {
            for (size_t i = 0; i < list.size(); ++i) {
                const auto [answer, delay] = answers.answerFor(service, {});
                EXPECT_LE(delay, core::Seconds(10)) << service;
                EXPECT_EQ(test::schemaProblems("response", host::answerJson(answer)), "")
                    << name << " " << service;
                ++checked;
            }
        }
        EXPECT_GE(checked, 5u) << name;
    }
}

TEST(DemoHost, AnswersInTurnOverHttpAndRefusesWhatIsNotARequest) {
    const dialogue::LoadResult r = dialogue::loadScript(kScripts + "banco.yaml");
    ASSERT_TRUE(r.ok());
    DemoHostOptions o;
    o.delayScale = 0;
    DemoHost demo(*r.script, o, {});
    const int port = demo.bind();
    std::thread server([&] { demo.serve(); });
    host::HostConfig c;
    c.url = "http://127.0.0.1:" + std::to_string(port);
    const auto host = host::makeHttpHost(c, {});
    std::vector<std::string> outcomes;
    for (int i = 0; i < 4; ++i) {
        dialogue::HostRequest q;
        q.id = static_cast<std::uint64_t>(i + 1);
        q.service = "saldo";
        auto call = host->start(q);
        std::optional<dialogue::HostAnswer> a;
        for (int wait = 0; wait < 500 && !a; ++wait) {
            a = call->poll();
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
        ASSERT_TRUE(a);
        outcomes.push_back(a->outcome);
    }
    EXPECT_EQ(outcomes, (std::vector<std::string>{"ok", "conta_nao_encontrada", "ok", "error"}));
    const std::string bad =
        "env -u LD_PRELOAD curl -s -o /dev/null -w '%{http_code}' -X POST -d 'nonsense' "
        "http://127.0.0.1:" +
        std::to_string(port) + "/v1/calls/saldo";
    FILE* p = ::popen(bad.c_str(), "r");
    char status[8] = {};
    ASSERT_NE(p, nullptr);
    ASSERT_NE(std::fgets(status, sizeof status, p), nullptr);
    ::pclose(p);
    EXPECT_STREQ(status, "400");
    demo.stop();
    server.join();
}

}  // namespace
}  // namespace rosto::demo_host
