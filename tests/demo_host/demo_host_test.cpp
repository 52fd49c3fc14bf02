// The reference host serves the shipped scripts' demo data: every answer it gives conforms to
// the response schema, and a request that is not one is refused with 400.

#include "rosto/demo_host/demo_host.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "rosto/core/file_io.hpp"
#include "rosto/dialogue/host.hpp"
#include "rosto/dialogue/session.hpp"
#include "rosto/host/host_protocol.hpp"
#include "rosto/host/http_host.hpp"
#include "support/json_schema.hpp"
#include "support/wording.hpp"

namespace rosto::demo_host {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const std::string kScripts = std::string(ROSTO_SOURCE_CONFIG_DIR) + "/scripts/";

TEST(DemoHost, EveryAnswerOfTheShippedDataConformsToTheSchema) {
    for (const char* name : {"banco.yaml", "aeroporto.yaml", "clinica.yaml", "recarga.yaml"}) {
        const dialogue::LoadResult r = dialogue::loadScript(kScripts + name);
        ASSERT_TRUE(r.ok()) << name;
        dialogue::DemoAnswers answers(*r.script);
        size_t checked = 0;
        // the longest a call of each service may take: an answer past it shows a timeout way
        std::map<std::string, core::Seconds> longest;
        for (const auto& n : r.script->nodes) {
            if (n.call && n.on.count(dialogue::kOutcomeTimeout)) {
                longest[n.call->service] = std::max(longest[n.call->service], n.call->timeout);
            }
        }
        for (const auto& [service, list] : r.script->demoAnswers) {
            for (size_t i = 0; i < list.size(); ++i) {
                const auto [answer, delay] = answers.answerFor(service, {});
                EXPECT_TRUE(delay <= core::Seconds(10) ||
                            (longest.count(service) && delay > longest[service]))
                    << service << ": a demo is quick, or shows the timeout way";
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
    demo.stop();
    server.join();
}

// curl's status line and body for `body` POSTed to `path` (with a JSON Content-Type unless
// `type` says otherwise).
std::pair<std::string, std::string> posted(int port, const std::string& path,
                                           const std::string& body,
                                           const std::string& type = "application/json") {
    const std::filesystem::path file = std::filesystem::path(::testing::TempDir()) / "body.json";
    std::ofstream(file) << body;
    const std::string command =
        "env -u LD_PRELOAD curl -s -w '\\n%{http_code}' -X POST " +
        (type.empty() ? std::string() : "-H 'Content-Type: " + type + "' ") + "--data-binary @" +
        file.string() + " http://127.0.0.1:" + std::to_string(port) + path;
    FILE* p = ::popen(command.c_str(), "r");
    std::string out;
    char chunk[512];
    while (p != nullptr && std::fgets(chunk, sizeof chunk, p) != nullptr) {
        out += chunk;
    }
    if (p != nullptr) {
        ::pclose(p);
    }
    const size_t cut = out.rfind('\n');
    return {cut == std::string::npos ? out : out.substr(cut + 1),
            cut == std::string::npos ? "" : out.substr(0, cut)};
}

const std::string kRequest =
    R"({"version":1,"terminal":"t1","session":"s1","call":7,"id":"s1-7","kind":"call",)"
    R"("service":"saldo","slots":{"conta":"123456"},"timeout_s":8})";

struct Served {
    explicit Served(const std::string& name, double delayScale = 0)
        : script(*dialogue::loadScript(kScripts + name).script),
          demo(script, options(delayScale), [this](const std::string& line) {
              std::lock_guard<std::mutex> lock(mutex);
              log.push_back(line);
          }) {
        port = demo.bind();
        server = std::thread([this] { demo.serve(); });
    }
    ~Served() {
        demo.stop();
        server.join();
    }
    static DemoHostOptions options(double delayScale) {
        DemoHostOptions o;
        o.delayScale = delayScale;
        return o;
    }
    std::string logged() {
        std::lock_guard<std::mutex> lock(mutex);
        std::string all;
        for (const auto& l : log) {
            all += l + "\n";
        }
        return all;
    }
    dialogue::Script script;
    std::mutex mutex;
    std::vector<std::string> log;
    DemoHost demo;
    int port = 0;
    std::thread server;
};

// A reference host takes only what the contract says: each break refused, naming the field.
TEST(DemoHost, RefusesEveryRequestTheSchemaRefusesNamingTheField) {
    Served s("banco.yaml");
    EXPECT_EQ(posted(s.port, "/v1/calls/saldo", kRequest).first, "200");
    const std::pair<std::string, std::string> breaks[] = {
        {R"("call":7)", R"("call":"7")"},
        {R"("conta":"123456")", R"("conta":123456)"},
        {R"("version":1)", R"("version":2)"},
        {R"("timeout_s":8)", R"("timeout_s":8,"extra":1)"},
        {R"("id":"s1-7",)", ""},
        {R"("kind":"call")", R"("kind":"poll")"},
    };
    const std::string named[] = {"call", "slots.conta", "version", "'extra'", "id", "kind"};
    for (size_t i = 0; i < std::size(breaks); ++i) {
        std::string body = kRequest;
        body.replace(body.find(breaks[i].first), breaks[i].first.size(), breaks[i].second);
        ASSERT_NE(test::schemaProblems("request", body), "")
            << "the schema refuses it too: " << body;
        const auto [status, answer] = posted(s.port, "/v1/calls/saldo", body);
        EXPECT_EQ(status, "400") << body;
        EXPECT_THAT(answer, HasSubstr(named[i])) << body;
    }
    EXPECT_EQ(posted(s.port, "/v1/calls/saldo", kRequest, "").first, "415")
        << "no Content-Type: not JSON as the contract says";
    EXPECT_EQ(posted(s.port, "/v1/calls/saldo", "nonsense").first, "400");
    EXPECT_THAT(s.logged(), HasSubstr("refused (400): 'extra' is not a field of the request"));
}

// The terminal's cancel reaches the host by the call's id: a call still waited for is not
// done (its long poll ends), one answered already is too late; a retry is answered as before.
TEST(DemoHost, ACancelNamesTheCallByItsIdAndIsAnsweredAsTheCallStands) {
    Served s("banco.yaml", 1);
    const std::string wait =
        R"({"version":1,"terminal":"t1","session":"s1","call":8,"id":"s1-8","kind":"wait",)"
        R"("service":"notas_retiradas","slots":{},"timeout_s":30})";
    std::pair<std::string, std::string> waited;
    std::thread customer([&] { waited = posted(s.port, "/v1/calls/notas_retiradas", wait); });
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    const std::string cancel =
        R"({"version":1,"terminal":"t1","session":"s1","call":8,"id":"s1-8",)"
        R"("service":"notas_retiradas","reason":"customer"})";
    const auto told = posted(s.port, "/v1/calls/notas_retiradas/cancel", cancel);
    customer.join();
    EXPECT_EQ(told.first, "200");
    EXPECT_THAT(told.second, HasSubstr(R"("outcome":"cancelled")"));
    EXPECT_EQ(test::schemaProblems("cancel", cancel), "");
    EXPECT_EQ(test::schemaProblems("response", told.second), "");
    EXPECT_EQ(waited.first, "409") << "the call cancelled is not answered as done";
    EXPECT_THAT(s.logged(), HasSubstr("cancel of notas_retiradas call s1-8 for terminal t1 "
                                      "(customer) → cancelled"));

    const auto first = posted(s.port, "/v1/calls/saldo", kRequest);
    const auto retry = posted(s.port, "/v1/calls/saldo", kRequest);
    EXPECT_EQ(first.second, retry.second) << "the same id: the same answer, not the next turn";
    std::string late = cancel;
    late.replace(late.find("notas_retiradas"), 15, "saldo");
    late.replace(late.find(R"("call":8)"), 8, R"("call":7)");
    late.replace(late.find("s1-8"), 4, "s1-7");
    EXPECT_THAT(posted(s.port, "/v1/calls/saldo/cancel", late).second,
                HasSubstr(R"("outcome":"too_late")"));
    EXPECT_THAT(s.logged(), HasSubstr("(a retry: answered as before)"));
}

// The shipped top-up's transcript through the reference host over HTTP, as a terminal with a
// host would run it: every answer fits, and the customer reaches the goodbye by the ways the
// demo data walks (its delays at once: a timeout the offline run shows is an ok here).
TEST(DemoHost, TheTopUpTranscriptRunsThroughItToTheGoodbye) {
    Served s("recarga.yaml");
    host::HostConfig c;
    c.url = "http://127.0.0.1:" + std::to_string(s.port);
    c.terminal = "recarga-01";
    const auto host = host::makeHttpHost(c, {});
    dialogue::Session session(
        s.script, test::shippedWording(), [] { return 10; }, host.get());
    std::set<std::string> visited;
    const auto seen = [&] {
        for (const auto& r : session.steps()) {
            visited.insert(r.entered.begin(), r.entered.end());
            // the demo data's one error is the host's own: anything else broke the contract
            EXPECT_TRUE(r.callProblem.empty() || r.callProblem == "the host answered error")
                << r.node << ": " << r.callProblem;
        }
    };
    session.begin();
    seen();
    std::istringstream lines(core::readFile(std::string(ROSTO_TEST_DATA_DIR) +
                                            "/../dialogue/transcripts/recarga.events"));
    for (std::string line; std::getline(lines, line);) {
        if (!line.empty() && line[0] != '#' && session.act(line)) {
            seen();
        }
    }
    for (const char* node : {"estudante", "creditado", "credito_falhou", "sistema_fora",
                             "pagamento_recusado", "cartao_invalido", "cancelado", "lista"}) {
        EXPECT_TRUE(visited.count(node)) << node;
    }
    EXPECT_EQ(session.last().node, "despedida");
    const std::string log = s.logged();
    EXPECT_THAT(log, HasSubstr("creditar call "));
    EXPECT_THAT(log, HasSubstr("for terminal recarga-01 → falha_credito"));
    EXPECT_THAT(log, Not(HasSubstr("refused")));
}

}  // namespace
}  // namespace rosto::demo_host
