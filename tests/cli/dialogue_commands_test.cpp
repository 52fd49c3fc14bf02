// rosto check-script and rosto dialogue, as an author uses them.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "rosto/core/file_io.hpp"
#include "support/cli_run.hpp"
#include "support/quiet_audio.hpp"
#include "support/temp_dir.hpp"

namespace rosto::cli {
namespace {

using test::run;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kScripts = std::string(ROSTO_SOURCE_CONFIG_DIR) + "/scripts/";

TEST(CheckScript, TheShippedScriptsPass) {
    const auto r = run({"check-script", kScripts + "banco.yaml", kScripts + "aeroporto.yaml",
                        kScripts + "clinica.yaml"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_THAT(r.out, HasSubstr("banco.yaml: 23 nodes, no error"));
}

TEST(CheckScript, EveryMistakeIsReportedAndTheStatusIs2) {
    test::TempDir dir;
    const auto file = dir.path() / "ruim.yaml";
    std::ofstream(file) << "start: inicio\nnodes:\n  inicio:\n    say: \"Olá {nome}!\"\n"
                           "    optons: []\n    next: fin\n";
    const auto r = run({"check-script", file.string()});
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_THAT(r.err, HasSubstr(file.string() + ":4:15: error: {nome}"));
    EXPECT_THAT(r.err, HasSubstr(file.string() + ":5:5: error: unknown key 'optons'"));
    EXPECT_THAT(r.err, HasSubstr(file.string() + ":6:11: error: next: no node named 'fin'"));
    EXPECT_THAT(r.err, HasSubstr("1 of 1 script with errors"));
}

TEST(CheckScript, WritesTheGraph) {
    test::TempDir dir;
    const auto dot = dir.path() / "banco.dot";
    const auto r = run({"check-script", "--dot", dot.string(), kScripts + "banco.yaml"});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string graph = core::readFile(dot);
    EXPECT_THAT(graph, HasSubstr("digraph dialogue {"));
    EXPECT_THAT(graph, HasSubstr("\"inicio\" -> \"conta_saldo\" [label=\"1 Saldo\"]"));
    EXPECT_THAT(graph, HasSubstr("style=dashed"));
    // every way of a call's answers, and where a call without an error way of its own goes
    EXPECT_THAT(graph, HasSubstr("\"consulta_saldo\" -> \"conta_nao_encontrada\" "
                                 "[label=\"conta_nao_encontrada\""));
    EXPECT_THAT(graph, HasSubstr("\"consulta_saldo\" -> \"sistema_fora\" [label=\"error\""));
    EXPECT_THAT(graph, HasSubstr("\"consulta_extrato\" -> call_failed"));
    EXPECT_THAT(graph, HasSubstr("label=\"respostas erradas\""));
}

TEST(Dialogue, ReplaysATranscriptAndNeverEchoesASecret) {
    test::TempDir dir;
    const auto events = dir.path() / "cliente.events";
    std::ofstream(events) << "# saldo\n1\n123456\n1\n0\n";
    const auto r = run({"dialogue", "--script", kScripts + "banco.yaml", "--events",
                        events.string(), "--hour", "9"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_THAT(r.out, HasSubstr("[inicio] Bom dia! Eu sou a Ana, do Banco Exemplo."));
    EXPECT_THAT(r.out, HasSubstr("> ****\n"));  // a fixed width: not even the length shows
    EXPECT_THAT(r.out, HasSubstr("R$ 1.234,56"));
    EXPECT_THAT(r.out, HasSubstr("[despedida] Obrigada por usar o Banco Exemplo."));
    EXPECT_THAT(r.out, Not(HasSubstr("123456")));
}

// The review's script: the goodbye reads back a code and a secret CPF. Repetir on the welcome
// screen after it says the invitation, not the last customer's words; a secret typed at the
// confirmation or after "Precisa de mais tempo?" is masked as well.
const char* kReservaScript = R"(service: Teste
start: inicio
nodes:
  inicio: { say: "Olá. Escolha.", options: [ { key: 1, label: "Reserva", next: pedir } ] }
  pedir: { ask: { slot: loc, kind: code, length: 6 }, say: "Digite o localizador.", next: pedir_cpf }
  pedir_cpf: { ask: { slot: cpf, kind: cpf, secret: true, confirm: true }, say: "Digite o CPF.", next: pronto }
  pronto: { say: "Reserva {loc} do CPF {cpf} confirmada.", next: fim }
  fim: { end: true, say: "Até logo." }
)";

TEST(Dialogue, RepeatOnTheWelcomeScreenNeverSaysTheLastCustomersWords) {
    test::TempDir dir;
    const auto script = dir.path() / "reserva.yaml";
    std::ofstream(script) << kReservaScript;
    const auto r =
        run({"dialogue", "--script", script.string()}, "1\nXK7P2Q\n52998224725\n1\nrepetir\n");
    ASSERT_EQ(r.status, 0) << r.err;
    const size_t cleared = r.out.find("(dados do cliente apagados)");
    ASSERT_NE(cleared, std::string::npos) << r.out;
    const std::string after = r.out.substr(cleared);
    EXPECT_THAT(after, Not(HasSubstr("X K 7 P 2 Q"))) << r.out;
    EXPECT_THAT(after, Not(HasSubstr("XK7P2Q"))) << r.out;
    EXPECT_THAT(after, Not(HasSubstr("25"))) << r.out;
    EXPECT_THAT(after, HasSubstr("Toque na tela para começar")) << r.out;
}

TEST(Dialogue, ASecretTypedAtItsConfirmationOrAfterMoreTimeIsMasked) {
    test::TempDir dir;
    const auto script = dir.path() / "reserva.yaml";
    std::ofstream(script) << kReservaScript;
    const auto r = run({"dialogue", "--script", script.string()},
                       "1\nXK7P2Q\n52998224725\n52998224725\ntimeout\ntimeout\n52998224725\n");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_THAT(r.out, Not(HasSubstr("52998224725"))) << r.out;
    EXPECT_THAT(r.out, HasSubstr("> XK7P2Q\n")) << "what is not secret is shown";
}

// --speak goes through eSpeak NG and the audio output (ALSA's null device here: not paced, so
// the test does not wait for the speech in real time).
TEST(Dialogue, SpeaksEachReply) {
    test::TempDir dir;
    test::useAlsaNullDevice(dir);
    const auto events = dir.path() / "cliente.events";
    std::ofstream(events) << "9\n";
    const auto r = run(
        {"dialogue", "--script", kScripts + "banco.yaml", "--events", events.string(), "--speak"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_THAT(r.out, HasSubstr("[atendente] Vou chamar um atendente."));
    EXPECT_EQ(r.err, "") << "the null device plays: no fallback warning";
}

TEST(Dialogue, RefusesABrokenScriptWithItsMessages) {
    test::TempDir dir;
    const auto file = dir.path() / "ruim.yaml";
    std::ofstream(file) << "start: nada\nnodes: {}\n";
    const auto r = run({"dialogue", "--script", file.string()});
    EXPECT_EQ(r.status, 2);
    EXPECT_THAT(r.err, HasSubstr(":1:8: error: start: no node named 'nada'"));
    EXPECT_THAT(r.err, HasSubstr("the script has errors; nothing was run"));
}

}  // namespace
}  // namespace rosto::cli
