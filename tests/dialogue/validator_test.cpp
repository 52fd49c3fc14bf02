// The script checker: one small broken script per kind of mistake, each message with its line
// and column; every problem of a file reported at once.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <fstream>

#include "dialogue/dialogue_support.hpp"
#include "rosto/dialogue/mood.hpp"
#include "rosto/dialogue/reply.hpp"
#include "support/largest_scripts.hpp"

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

// A brand's colours are held to the same contrast as the kiosk's own: each text the kiosk
// writes on them, named at the colour's line and column.
TEST(ScriptCheck, TheServicesLookIsCheckedForContrastAndItsLogoForItsPlace) {
    EXPECT_EQ(messagesOf("look: { primary: \"#0B5D3B\", accent: \"#FFD24A\", background: "
                         "\"#E8EEEA\" }\n" +
                         base()),
              "");
    const std::string pale = messagesOf("look:\n  primary: \"#7FB3FF\"\n" + base());
    EXPECT_THAT(pale, HasSubstr("roteiro.yaml:2:12: error: look.primary: the buttons' labels and "
                                "the header's name (#FFFFFF) on #7FB3FF stand out only 2.1:1; at "
                                "least 4.5:1 is needed"));
    EXPECT_THAT(messagesOf("look: { accent: \"#404040\" }\n" + base()),
                HasSubstr("look.accent: the options' keys and the word being spoken"));
    EXPECT_THAT(messagesOf("look: { background: \"#202020\" }\n" + base()),
                HasSubstr("look.background: the notices"));
    EXPECT_THAT(messagesOf("look: { primary: \"#1D5AA8\", background: \"#1D5AA9\" }\n" + base()),
                HasSubstr("the buttons against the backdrop"));
    EXPECT_THAT(messagesOf("look: { primary: \"verde\" }\n" + base()),
                HasSubstr("roteiro.yaml:1:18: error: look.primary: expected a colour as #RRGGBB, "
                          "found 'verde'"));
    EXPECT_THAT(messagesOf("look: { logo: logo.svg }\n" + base()),
                HasSubstr("look.logo: 'logo.svg' is not a PNG (render an SVG to PNG first"));
    EXPECT_THAT(messagesOf("look: { logo: ../logo.png }\n" + base()),
                HasSubstr("look.logo: '../logo.png' must be a path inside the script's folder"));
    EXPECT_THAT(messagesOf("look: { logo: nada.png }\n" + base()),
                HasSubstr("look.logo: cannot open file 'nada.png'"));
    EXPECT_THAT(messagesOf("look: { cor: \"#000000\" }\n" + base()),
                HasSubstr("unknown key 'cor'"));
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

// taken: greys the options that set a slot, so it must name one some option sets.
TEST(ScriptCheck, TakenNamesASlotAnOptionSets) {
    const std::string script = base(
        "    options:\n"
        "      - { key: 1, label: \"8h\", next: ocupado, set: { hora: \"08:00\" } }\n"
        "      - { key: 2, label: \"Sair\", next: fim }\n",
        "  ocupado:\n"
        "    say: \"Ocupado.\"\n"
        "    taken: [horario]\n"
        "    next: inicio\n");
    EXPECT_THAT(messagesOf(script),
                HasSubstr("roteiro.yaml:13:12: error: node 'ocupado': taken: no option sets the "
                          "slot 'horario'"));
    std::string fixed = script;
    fixed.replace(fixed.find("[horario]"), 9, "[hora]");
    EXPECT_EQ(messagesOf(fixed), "");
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
    EXPECT_THAT(m, HasSubstr("roteiro.yaml:14:17: error: {conta}: the slot 'conta' is not filled "
                             "on every path to node 'saldo'"));
    EXPECT_THAT(m, HasSubstr("roteiro.yaml:14:54: error: {limte}: no slot, no data value and no "
                             "call's receive is named 'limte'"));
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
    EXPECT_THAT(m, HasSubstr("roteiro.yaml:5:25: error: {saldo:money}: the data value 'dez reais' "
                             "cannot be written as money"));
    EXPECT_THAT(m, HasSubstr("{hora:time}: the data value '25:00' cannot be written as time"));
    EXPECT_THAT(m, HasSubstr("roteiro.yaml:10:11: error: {dia:money}: the slot 'dia' holds date "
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

// Issue 47: a node's mood is one of four, checked like every other key.
TEST(ScriptCheck, AMoodIsOneOfFour) {
    EXPECT_EQ(messagesOf(base("    mood: attentive\n    options:\n"
                              "      - { key: 1, label: \"Saldo\", next: fim }\n")),
              "");
    EXPECT_THAT(messagesOf(base("    mood: feliz\n    options:\n"
                                "      - { key: 1, label: \"Saldo\", next: fim }\n")),
                HasSubstr("roteiro.yaml:5:11: error: mood: expected neutral, smile, attentive or "
                          "concern, found 'feliz'"));
}

// Without `mood:` the face follows what the node does: a smile at the welcome, the greeting and
// the goodbye,
// attention while a question waits, concern on an error way and at the hand-off, neutral for a
// message or a call under way; a node's own mood wins.
TEST(Mood, FollowsWhatTheNodeDoesUnlessItSaysItsOwn) {
    const test::ScriptFixture fixture(
        "start: inicio\n"
        "nodes:\n"
        "  inicio:\n"
        "    say: \"Olá!\"\n"
        "    options:\n"
        "      - { key: 1, label: \"Saldo\", next: consulta }\n"
        "      - { key: 2, label: \"Aviso\", next: aviso }\n"
        "      - { key: 3, label: \"Atendente\", next: atendente }\n"
        "      - { key: 4, label: \"Outro\", next: menu }\n"
        "  menu:\n"
        "    say: \"O que mais?\"\n"
        "    options:\n"
        "      - { key: 1, label: \"Saldo\", next: consulta }\n"
        "  consulta:\n"
        "    say: \"Vou consultar.\"\n"
        "    call: { service: saldo, receive: [saldo] }\n"
        "    next: saldo\n"
        "    on: { error: fora }\n"
        "  saldo:\n"
        "    say: \"O saldo é {saldo}.\"\n"
        "    next: fim\n"
        "  aviso:\n"
        "    say: \"Hoje a agência não abre.\"\n"
        "    mood: concern\n"
        "    next: fim\n"
        "  fora:\n"
        "    say: \"O sistema não respondeu.\"\n"
        "    next: fim\n"
        "  atendente:\n"
        "    handoff: true\n"
        "    say: \"Vou chamar um atendente.\"\n"
        "  fim:\n"
        "    end: true\n"
        "    say: \"Até logo!\"\n",
        "saldo: \"10,00\"\n");
    const Script& script = fixture.script();
    const auto mood = [&](Reply::Screen screen, const std::string& node) {
        Reply r;
        r.screen = screen;
        r.node = node;
        return moodOf(script, r);
    };
    EXPECT_EQ(mood(Reply::Screen::Welcome, ""), Mood::Smile);
    EXPECT_EQ(mood(Reply::Screen::Menu, "inicio"), Mood::Smile) << "the greeting";
    EXPECT_EQ(mood(Reply::Screen::Menu, "menu"), Mood::Attentive);
    EXPECT_EQ(mood(Reply::Screen::Waiting, "consulta"), Mood::Neutral);
    EXPECT_EQ(mood(Reply::Screen::Message, "saldo"), Mood::Neutral);
    EXPECT_EQ(mood(Reply::Screen::Message, "fora"), Mood::Concern) << "an error way";
    EXPECT_EQ(mood(Reply::Screen::Handoff, "atendente"), Mood::Concern);
    EXPECT_EQ(mood(Reply::Screen::Message, "fim"), Mood::Smile) << "the goodbye";
    EXPECT_EQ(mood(Reply::Screen::Message, "aviso"), Mood::Concern) << "its own";
    for (const Mood m : {Mood::Neutral, Mood::Smile, Mood::Attentive, Mood::Concern}) {
        EXPECT_EQ(moodNamed(nameOf(m)), m);
    }
    EXPECT_EQ(moodNamed("Smile"), std::nullopt);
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

// A circle of nodes that only speak is reported once, from its node written first.
TEST(ScriptCheck, ACircleOfMessagesIsReportedOnce) {
    const std::string m =
        messagesOf(base("    options:\n      - { key: 1, label: \"Saldo\", next: b }\n",
                        "  a:\n    say: \"A.\"\n    next: b\n  b:\n    say: \"B.\"\n    next: c\n"
                        "  c:\n    say: \"C.\"\n    next: a\n"));
    EXPECT_THAT(m, HasSubstr("roteiro.yaml:10:3: error: nodes a → b → c → a go round without "
                             "waiting for the customer"));
    EXPECT_EQ(m.find("go round"), m.rfind("go round")) << m;
}

// A script is the operator's, but it runs on a public terminal: what would exhaust the terminal
// or reach outside the script's folder is refused, with the place.
TEST(ScriptCheck, YamlAliasesAreRefused) {
    EXPECT_THAT(messagesOf("start: inicio\nnodes:\n  inicio:\n    say: &ola \"Olá!\"\n"
                           "    options:\n      - { key: 1, label: \"Saldo\", next: fim }\n"
                           "  fim:\n    end: true\n    say: *ola\n"),
                HasSubstr("roteiro.yaml:9:10: error: YAML aliases (*name) are not accepted"));
}

// The review's bomb: one 100 KB anchor used 2000 times (279 MB once accepted).
TEST(ScriptCheck, AnAliasBombIsRefusedBeforeItIsExpanded) {
    std::string yaml = "start: inicio\nnodes:\n  inicio:\n    say: &big \"" +
                       std::string(100000, 'a') + "\"\n    noinput: [";
    for (int i = 0; i < 2000; ++i) {
        yaml += i ? ", *big" : "*big";
    }
    yaml += "]\n    next: inicio\n";
    const test::ScriptFixture f(yaml);
    EXPECT_FALSE(f.result.ok());
    EXPECT_THAT(f.messages(), HasSubstr("YAML aliases (*name) are not accepted"));
}

// Found by the script fuzzer: a stream yaml-cpp's parser went round in for ever when asked for
// its next document (the alias check read them all). One document is read, as YAML::Load does.
TEST(ScriptCheck, AMalformedStreamIsRefusedNotReadForEver) {
    const LoadResult r =
        loadScript(std::string(ROSTO_TEST_DATA_DIR) + "/scripts/malformed-stream.yaml");
    EXPECT_FALSE(r.ok());
    ASSERT_FALSE(r.diagnostics.empty());
    EXPECT_THAT(r.diagnostics[0].format(), HasSubstr("malformed-stream.yaml:2:7: error:"));
}

TEST(ScriptCheck, TooManyNodesAreRefused) {
    std::string yaml = "start: n0\nnodes:\n";
    for (int i = 0; i < 10000; ++i) {
        yaml += "  n" + std::to_string(i) + ": { say: \"Mensagem.\", next: n" +
                std::to_string(i + 1) + " }\n";
    }
    yaml += "  n10000: { end: true, say: \"Fim.\" }\n";
    EXPECT_THAT(messagesOf(yaml), HasSubstr("roteiro.yaml:3:3: error: nodes: 10001 nodes, more "
                                            "than 2000"));
}

// The longest chain allowed passes, and every check of it: the validator is linear in it.
TEST(ScriptCheck, TheLongestChainOfMessagesAllowedIsChecked) {
    std::string yaml = "start: n0\nnodes:\n";
    for (size_t i = 0; i + 1 < kMaxNodes; ++i) {
        yaml += "  n" + std::to_string(i) + ": { say: \"Mensagem.\", next: n" +
                std::to_string(i + 1) + " }\n";
    }
    yaml += "  n" + std::to_string(kMaxNodes - 1) + ": { end: true, say: \"Fim.\" }\n";
    const test::ScriptFixture f(yaml);
    EXPECT_TRUE(f.result.ok()) << f.messages();
    EXPECT_EQ(f.script().nodes.size(), kMaxNodes);
}

// The process's peak resident memory in MB, as the kernel counts it.
double peakMb() {
    rusage usage{};
    ::getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024;
}

#if defined(__SANITIZE_ADDRESS__)
// AddressSanitizer keeps freed memory in quarantine (256 MB by default): the bound still holds
// the gigabytes out
constexpr double kMostCheckingMb = 1000;
#else
constexpr double kMostCheckingMb = 200;
#endif

// The largest scripts of the shapes that once took gigabytes (a set of every slot copied into
// every node) are checked within a bound on memory far above what they need (a few MB) and far
// below what they took (3.6 GB and 680 MB); the time is rosto_bench's BM_CheckLargestScript.
TEST(ScriptCheck, TheLargestScriptsAreCheckedInBoundedMemory) {
    for (const std::string& yaml : {test::longAskChainScript(), test::manySlotsScript()}) {
        ASSERT_LT(yaml.size(), kMaxScriptBytes);
        const double before = peakMb();
        const test::ScriptFixture f(yaml);
        EXPECT_TRUE(f.result.ok()) << f.messages().substr(0, 2000);
        EXPECT_LT(peakMb() - before, kMostCheckingMb) << yaml.size() << " bytes";
    }
}

TEST(ScriptCheck, AThousandMistakesAreAHundredAndACount) {
    std::string yaml = "start: inicio\n";
    for (int i = 0; i < 1000; ++i) {
        yaml += "k" + std::to_string(i) + ": 1\n";
    }
    const test::ScriptFixture f(yaml + base().substr(std::string("start: inicio\n").size()));
    ASSERT_EQ(f.result.diagnostics.size(), kMaxDiagnostics + 1);
    EXPECT_THAT(f.result.diagnostics.back().message,
                HasSubstr("and 900 more problems (the first 100 are shown)"));
    EXPECT_FALSE(f.result.ok());
}

TEST(ScriptCheck, ASlotSaidBeforeEveryPathFillsItIsStillFound) {
    std::string yaml = test::longAskChainScript(50);
    // a way from the middle of the chain to its end, round the asks between
    yaml.replace(yaml.find("    next: a21\n"), 14, "    next: a21\n    fail: a30\n");
    EXPECT_THAT(messagesOf(yaml), HasSubstr("{v29}: the slot 'v29' is not filled on every path "
                                            "to node 'a30'"));
}

TEST(ScriptCheck, SentencesAndAlternativesAreBounded) {
    EXPECT_THAT(messagesOf(base(
                    "", "  longo:\n    say: \"" + std::string(601, 'a') + "\"\n    next: fim\n")),
                HasSubstr("node 'longo': a sentence of 601 characters, more than 600"));
    std::string many = "    noinput: [";
    for (int i = 0; i < 17; ++i) {
        many += i ? ", \"Oi.\"" : "\"Oi.\"";
    }
    EXPECT_THAT(messagesOf(base(many + "]\n    options:\n      - { key: 1, label: \"Saldo\", "
                                       "next: fim }\n")),
                HasSubstr("noinput: 17 sentences, more than 16 said in turn"));
}

// Names reach the operator's log (a forged journal line) and file names (a path).
TEST(ScriptCheck, NamesAreLowerCaseLettersDigitsAndUnderscores) {
    for (const std::string name : {"\"a\\nrosto: kiosk: started\"", "\"../x\"", "Inicio", "a-b"}) {
        EXPECT_THAT(messagesOf("start: inicio\nnodes:\n  inicio:\n    say: \"Oi.\"\n    next: " +
                               name + "\n  " + name + ": { end: true, say: \"Fim.\" }\n"),
                    HasSubstr("error: node name '"))  // quoted, control characters as \\xNN
            << name;
    }
    // every message about it stays on its own line
    const std::string forged = messagesOf(
        "start: inicio\nnodes:\n  inicio:\n    say: \"Oi.\"\n    next: \"a\\nrosto: x\"\n");
    EXPECT_THAT(forged, HasSubstr("next: no node named 'a\\x0arosto: x'"));
    EXPECT_THAT(forged, Not(HasSubstr("\nrosto: x")));
    EXPECT_THAT(messagesOf(base("    ask: { slot: \"Conta/1\", kind: digits }\n    next: fim\n")),
                HasSubstr("error: slot 'Conta/1': expected a name of 1 to 64 lower-case letters"));
}

TEST(ScriptCheck, TheDataFileAndThePresenterStayInsideTheScriptsFolder) {
    EXPECT_THAT(messagesOf("data: /etc/passwd\n" + base()),
                HasSubstr("roteiro.yaml:1:7: error: data: '/etc/passwd' must be a path inside "
                          "the script's folder"));
    EXPECT_THAT(messagesOf("data: ../dados.yaml\n" + base()),
                HasSubstr("data: '../dados.yaml' must be a path inside the script's folder"));
    EXPECT_THAT(messagesOf("presenter: /tmp\n" + base()),
                HasSubstr("presenter: '/tmp' must be a path inside the script's folder"));
    {
        test::ScriptFixture f("data: fora.yaml\n" + base());
        std::filesystem::create_symlink("/etc/hostname", f.dir.path() / "fora.yaml");
        f.result = loadScript(f.dir.path() / "roteiro.yaml");
        EXPECT_THAT(f.messages(), HasSubstr("data: 'fora.yaml' leads out of the script's folder"));
    }
    {
        test::ScriptFixture f("data: dados.yaml\n" + base(), "saldo: \"10\"\n");
        std::filesystem::permissions(f.dir.path() / "dados.yaml",
                                     std::filesystem::perms::others_write,
                                     std::filesystem::perm_options::add);
        f.result = loadScript(f.dir.path() / "roteiro.yaml");
        EXPECT_THAT(f.messages(), HasSubstr("data: 'dados.yaml' can be changed by other users"));
    }
}

TEST(ScriptCheck, AFileInAFolderOthersCanWriteOrOfAnotherUserIsRefused) {
    namespace fs = std::filesystem;
    {
        test::ScriptFixture f("data: partilhada/dados.yaml\n" + base());
        fs::create_directory(f.dir.path() / "partilhada");
        std::ofstream(f.dir.path() / "partilhada/dados.yaml") << "saldo: \"10\"\n";
        fs::permissions(f.dir.path() / "partilhada", fs::perms::all);  // 0777
        f.result = loadScript(f.dir.path() / "roteiro.yaml");
        EXPECT_THAT(f.messages(), HasSubstr("data: 'partilhada/dados.yaml' is in a folder other "
                                            "users can write to"));
    }
    if (::geteuid() == 0) {  // only root can give a file away
        test::ScriptFixture f("data: dados.yaml\n" + base(), "saldo: \"10\"\n");
        ASSERT_EQ(::chown((f.dir.path() / "dados.yaml").c_str(), 12345, 12345), 0);
        f.result = loadScript(f.dir.path() / "roteiro.yaml");
        EXPECT_THAT(f.messages(),
                    HasSubstr("data: 'dados.yaml' belongs to another user (uid 12345)"));
    }
}

TEST(ScriptCheck, ALogoIsABoundedPngFileNotAFifoOrAHugeImage) {
    // a PNG's signature and header, as its first 24 bytes say it: all the checker reads
    const auto png = [](std::uint32_t width, std::uint32_t height) {
        std::string h = "\x89PNG\r\n\x1a\n";
        h += std::string("\0\0\0\x0dIHDR", 8);
        for (const std::uint32_t v : {width, height}) {
            for (int shift = 24; shift >= 0; shift -= 8) {
                h += static_cast<char>((v >> shift) & 0xff);
            }
        }
        return h + std::string("\x08\x06\0\0\0", 5);
    };
    const auto check = [&](const std::string& bytes) {
        test::ScriptFixture f("look: { logo: logo.png }\n" + base());
        std::ofstream(f.dir.path() / "logo.png", std::ios::binary) << bytes;
        f.result = loadScript(f.dir.path() / "roteiro.yaml");
        return f.messages();
    };
    EXPECT_EQ(check(png(96, 96)), "");
    EXPECT_EQ(check(png(1024, 1024)), "");
    EXPECT_THAT(check(png(8000, 8000)),
                HasSubstr("roteiro.yaml:1:15: error: look.logo: 'logo.png' is 8000×8000 pixels; a "
                          "logo is at most 1024×1024"));
    EXPECT_THAT(check(png(96, 4000)), HasSubstr("is 96×4000 pixels"));
    EXPECT_THAT(check("GIF89a, not a PNG at all"), HasSubstr("'logo.png' is not a PNG file"));
    test::ScriptFixture f("look: { logo: logo.png }\n" + base());
    ASSERT_EQ(::mkfifo((f.dir.path() / "logo.png").c_str(), 0600), 0);
    f.result = loadScript(f.dir.path() / "roteiro.yaml");  // must not wait for a writer
    EXPECT_THAT(f.messages(), HasSubstr("look.logo: 'logo.png' is not a file"));
}

TEST(ScriptCheck, AShortSecretIsAWarning) {
    const test::ScriptFixture f(
        base("    ask: { slot: pin, kind: digits, length: 4, secret: true }\n    next: fim\n"));
    EXPECT_TRUE(f.result.ok());
    EXPECT_THAT(f.messages(), HasSubstr("warning: node 'inicio': a secret that can be shorter "
                                        "than 6 characters"));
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
    EXPECT_THAT(m, HasSubstr("roteiro.yaml:4:15: error: {nome}: no slot, no data value"));
    EXPECT_THAT(m, HasSubstr("roteiro.yaml:5:5: error: unknown key 'optons'"));
    EXPECT_THAT(m, HasSubstr("roteiro.yaml:6:11: error: next: no node named 'fin'"));
}

// What a new author tripped over: one mistake, one message, and not its consequences.
TEST(ScriptCheck, OneBrokenWayIsOneErrorNotItsConsequences) {
    const std::string m = messagesOf(
        "start: inicio\nnodes:\n  inicio:\n    say: \"Olá\"\n    next: menuu\n"
        "  menu:\n    say: \"Escolha\"\n    options:\n      - { key: 1, label: \"A\", next: a }\n"
        "  a:\n    say: \"A\"\n    next: fim\n  fim:\n    say: \"Tchau\"\n    end: true\n");
    EXPECT_THAT(m, HasSubstr("roteiro.yaml:5:11: error: next: no node named 'menuu' — did you "
                             "mean menu?"));
    EXPECT_THAT(m, Not(HasSubstr("cannot be reached"))) << m;
    const std::string misspelled = messagesOf(
        "start: inicio\nnodes:\n  inicio:\n    say: \"Olá\"\n    nxt: fim\n"
        "  fim:\n    say: \"Tchau\"\n    end: true\n");
    EXPECT_THAT(misspelled, HasSubstr("unknown key 'nxt' — did you mean next?"));
    EXPECT_THAT(misspelled, Not(HasSubstr("has no way out")));
    EXPECT_THAT(misspelled, HasSubstr("node 'fim' cannot be reached from the start ('inicio') "
                                      "(perhaps because of the error at 3:3)"));
}

TEST(ScriptCheck, AWrongKindIsOneMessageWithThePortugueseWordUnderstood) {
    const std::string m = messagesOf(
        "start: inicio\nnodes:\n  inicio:\n    ask: { slot: dia, kind: dia }\n"
        "    say: \"Que dia?\"\n    next: fim\n  fim:\n    say: \"Dia {dia:date}\"\n"
        "    end: true\n");
    EXPECT_THAT(
        m, HasSubstr("kind: expected digits, cpf, date, day, yesno, code or money, found 'dia' — "
                     "did you mean day?"));
    EXPECT_THAT(m, Not(HasSubstr("needs a kind")));
    EXPECT_THAT(m, Not(HasSubstr("cannot be written as date")));
    EXPECT_EQ(std::count(m.begin(), m.end(), '\n'), 1) << m;
}

TEST(ScriptCheck, AQuoteLeftOpenIsReportedWhereItWasOpened) {
    const std::string m = messagesOf(
        "start: inicio\nnodes:\n  inicio:\n    say: \"Olá, tudo bem?\n    next: fim\n"
        "  fim:\n    say: \"Tchau\"\n    end: true\n");
    EXPECT_THAT(m, HasSubstr("roteiro.yaml:4:10: error: YAML syntax: the quote opened here is not "
                             "closed on its line"))
        << m;
    EXPECT_THAT(messagesOf("start: inicio\nnodes: { inicio: { say: \"x\", end: true }\n"),
                HasSubstr("is not closed by its '}'"));
}

// A placeholder's problem is reported where the placeholder is, in a folded text too.
TEST(ScriptCheck, APlaceholderInAFoldedTextIsReportedWhereItIsWritten) {
    const std::string m = messagesOf(
        "start: inicio\nnodes:\n  inicio:\n    say: >-\n      Olá, bem-vindo.\n"
        "      O saldo é {sald:money}.\n    end: true\n");
    EXPECT_THAT(m, HasSubstr("roteiro.yaml:6:17: error: {sald:money}: no slot")) << m;
}

}  // namespace
}  // namespace rosto::dialogue
