// rosto host-check, as a host team runs it before a terminal is pointed at its systems: against
// the reference host it is clean for every shipped script, and each break of a host that does
// not keep the contract is named.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <thread>

#include "rosto/demo_host/demo_host.hpp"
#include "rosto/dialogue/script.hpp"
#include "support/cli_run.hpp"
#include "support/temp_dir.hpp"

namespace rosto::cli {
namespace {

using test::run;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kScripts = std::string(ROSTO_SOURCE_CONFIG_DIR) + "/scripts/";

// The reference host serving `script`'s demo data at once, on a free port.
struct Served {
    explicit Served(const std::filesystem::path& file)
        : script(*dialogue::loadScript(file).script), demo(script, quick(), {}) {
        port = demo.bind();
        thread = std::thread([this] { demo.serve(); });
    }
    ~Served() {
        demo.stop();
        thread.join();
    }
    static demo_host::DemoHostOptions quick() {
        demo_host::DemoHostOptions o;
        o.delayScale = 0;
        return o;
    }
    std::string url() const { return "http://127.0.0.1:" + std::to_string(port); }
    dialogue::Script script;
    demo_host::DemoHost demo;
    int port = 0;
    std::thread thread;
};

TEST(HostCheck, TheReferenceHostKeepsTheContractOfEveryShippedScript) {
    for (const char* name : {"banco", "aeroporto", "clinica", "recarga"}) {
        const std::string script = kScripts + name + ".yaml";
        Served host(script);
        const auto r = run({"host-check", "--script", script, host.url()});
        EXPECT_EQ(r.status, 0) << name << "\n" << r.out << r.err;
        EXPECT_THAT(r.out, HasSubstr("every one fits " + script)) << name;
        EXPECT_THAT(r.out, Not(HasSubstr("BREAK"))) << name;
        EXPECT_THAT(r.out, Not(HasSubstr("no demo value"))) << name;
    }
}

// A host whose answers the terminal's script cannot use: each break on its own line, named.
TEST(HostCheck, EachBreakOfAHostIsNamedAndTheStatusIs1) {
    test::TempDir dir;
    const std::string nodes =
        "nodes:\n  inicio:\n    say: \"Olá\"\n"
        "    call: { service: saldo, receive: [saldo], idempotent: true }\n"
        "    next: fim\n    on: { bloqueada: bloq }\n"
        "  bloq:\n    say: \"Bloqueada.\"\n    end: true\n";
    // the host's side: answers a money value as words, an ok without it, an unknown outcome
    std::ofstream(dir.path() / "host.yaml")
        << "start: inicio\ndata: host-dados.yaml\n"
        << nodes << "  fim:\n    say: \"Saldo {saldo}.\"\n    end: true\n";
    std::ofstream(dir.path() / "host-dados.yaml")
        << "services:\n  saldo:\n    - { outcome: ok, values: { saldo: \"abc\" } }\n"
           "    - { outcome: ok }\n    - { outcome: talvez }\n";
    std::ofstream(dir.path() / "terminal.yaml")
        << "start: inicio\ndata: dados.yaml\n"
        << nodes << "  fim:\n    say: \"Saldo {saldo:money}.\"\n    end: true\n";
    std::ofstream(dir.path() / "dados.yaml")
        << "services:\n  saldo:\n    - { outcome: ok, values: { saldo: \"10,00\" } }\n"
           "    - { outcome: ok, values: { saldo: \"1,00\" } }\n    - { outcome: bloqueada }\n";
    Served host(dir.path() / "host.yaml");
    const auto r =
        run({"host-check", "--script", (dir.path() / "terminal.yaml").string(), host.url()});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    EXPECT_THAT(r.out, HasSubstr("BREAK saldo (node inicio, answer 1 of 3): ok in "));
    EXPECT_THAT(r.out, HasSubstr("values.saldo 'abc' cannot be written as money"));
    EXPECT_THAT(r.out, HasSubstr("the host's ok answer to 'saldo' lacks 'saldo'"));
    EXPECT_THAT(r.out, HasSubstr("the host answered 'talvez', which node 'inicio' has no way for "
                                 "(its ways: ok and bloqueada)"));
    EXPECT_THAT(r.out, HasSubstr("3 break the contract"));
    EXPECT_THAT(r.err, HasSubstr("3 of 3 answers break the contract"));

    const auto nobody = run(
        {"host-check", "--script", (dir.path() / "terminal.yaml").string(), "http://127.0.0.1:1"});
    EXPECT_EQ(nobody.status, 1);
    EXPECT_THAT(nobody.out, HasSubstr("unreachable: the host could not be asked"));
}

}  // namespace
}  // namespace rosto::cli
