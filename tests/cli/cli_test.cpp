// The `rosto visemes` command-line contract, driven through runCli.

#include "rosto/cli/cli.hpp"
#include "support/cli_run.hpp"
#include "support/temp_dir.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <regex>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

namespace rosto::cli {
namespace {

using test::run;
using ::testing::HasSubstr;
using ::testing::StartsWith;

std::string dataFile(const std::string& name) {
    return std::string(ROSTO_TEST_DATA_DIR) + "/" + name;
}

TEST(CliVisemes, PrintsHeaderAndOneRowPerPhone) {
    const auto r = run({"visemes", "--phones", "-"}, "# 100\np 60\na 85.5\nɾ 40\n");
    EXPECT_EQ(r.status, kExitOk) << r.err;
    EXPECT_EQ(r.out,
              "start_ms\tduration_ms\tphone\tviseme\timage\n"
              "0\t100\t#\t#\t1\n"
              "100\t60\tp\tp1\t2\n"
              "160\t85.5\ta\ta\t26\n"
              "245.5\t40\tɾ\tɾ1\t22\n");
    EXPECT_EQ(r.err, "");
}

TEST(CliVisemes, ExplainAddsContextColumns) {
    const auto r = run({"visemes", "--phones", "-", "--explain"},
                       "p 60\na 80\nɾ 40\nt 50\ni 60\nd 40\nʊ 60\n");
    ASSERT_EQ(r.status, kExitOk) << r.err;
    std::istringstream lines(r.out);
    std::string line;
    std::getline(lines, line);
    EXPECT_EQ(line, "start_ms\tduration_ms\tphone\tviseme\timage\tleft\tright\trule");
    std::getline(lines, line);
    EXPECT_EQ(line, "0\t60\tp\tp1\t2\t#\tA\tonset");
    std::getline(lines, line);
    EXPECT_EQ(line, "60\t80\ta\ta\t26\tp\tɾ\tvowel");
    std::getline(lines, line);
    EXPECT_EQ(line, "140\t40\tɾ\tɾ1\t22\tA\tA\tcoda");
    std::getline(lines, line);
    EXPECT_EQ(line, "180\t50\tt\tt1\t6\tA\tI\tonset");
    std::getline(lines, line);
    EXPECT_EQ(line, "230\t60\ti\ti2\t25\tt\tt\tvowel-context");
}

TEST(CliVisemes, ReadsTextGrid) {
    const auto r = run({"visemes", "--textgrid", dataFile("pato.TextGrid")});
    ASSERT_EQ(r.status, kExitOk) << r.err;
    EXPECT_EQ(r.out,
              "start_ms\tduration_ms\tphone\tviseme\timage\n"
              "0\t50\t#\t#\t1\n"
              "50\t70\tp\tp1\t2\n"
              "120\t130\ta\ta\t26\n"
              "250\t60\tt\tt1\t6\n"
              "310\t90\tʊ\tʊ\t30\n"
              "400\t100\t#\t#\t1\n");
}

TEST(CliVisemes, MalformedFileExits2WithFileLineAndNoStdout) {
    const auto r = run({"visemes", "--phones", dataFile("bad_duration.phones")});
    EXPECT_EQ(r.status, kExitBadInput);
    EXPECT_EQ(r.out, "");
    EXPECT_THAT(r.err, HasSubstr("bad_duration.phones:2: bad duration '-5'"));
}

// Input echoed in a message never reaches the terminal raw: an escape sequence in a phone or a
// file name, a NUL, a 2 MB symbol.
TEST(CliMessages, ControlCharactersAreEscapedAndLongInputCut) {
    const auto name = run({"visemes", "--phones", "no-such\x1b[2J.phones"});
    EXPECT_EQ(name.status, kExitBadInput);
    EXPECT_THAT(name.err, HasSubstr("no-such\\x1b[2J.phones"));
    EXPECT_EQ(name.err.find('\x1b'), std::string::npos) << name.err;
    const auto phone =
        run({"visemes", "--phones", "-"}, std::string("p 60\n\x1b]0;x\x07\0 80\n", 16));
    EXPECT_EQ(phone.status, kExitBadInput);
    EXPECT_THAT(phone.err, HasSubstr("\\x1b]0;x\\x07"));
    EXPECT_EQ(phone.err.find('\x07'), std::string::npos) << phone.err;
    EXPECT_EQ(phone.err.find('\0'), std::string::npos);
    EXPECT_THAT(phone.err, HasSubstr("\\x07\\x00'")) << "the NUL shown, not ending the message";
    const auto huge = run({"visemes", "--phones", "-"}, std::string(2'000'000, 'q') + " 80\n");
    EXPECT_EQ(huge.status, kExitBadInput);
    EXPECT_LT(huge.err.size(), 2000u) << "the symbol is cut, not echoed whole";
    EXPECT_THAT(huge.err, HasSubstr("'" + std::string(60, 'q') + "…'"));
    EXPECT_THAT(huge.err, HasSubstr("…"));
    const auto command = run({"vi\x1bsemes"});
    EXPECT_THAT(command.err, HasSubstr("unknown command 'vi\\x1bsemes'"));
}

TEST(CliVisemes, UnknownPhoneExits2AndListsAccepted) {
    const auto r = run({"visemes", "--phones", "-"}, "p 60\na 80\nQ 10\n");
    EXPECT_EQ(r.status, kExitBadInput);
    EXPECT_EQ(r.out, "");
    EXPECT_THAT(r.err, HasSubstr("<stdin>:3: unknown phone symbol 'Q'; accepted (IPA): #"));
}

TEST(CliVisemes, TextGridWithoutIntervalTierExits2) {
    const auto r =
        run({"visemes", "--textgrid", "-"},
            "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n0\n1\n<exists>\n0\n");
    EXPECT_EQ(r.status, kExitBadInput);
    EXPECT_THAT(r.err, HasSubstr("<stdin>: missing tier"));
}

TEST(CliVisemes, ArgumentErrorsExit2) {
    EXPECT_EQ(run({"visemes"}).status, kExitBadInput);
    EXPECT_THAT(run({"visemes"}).err,
                HasSubstr("exactly one of --phones FILE, --textgrid FILE or --text"));
    EXPECT_EQ(run({"visemes", "--phones", "-", "--textgrid", "x"}).status, kExitBadInput);
    const auto noValue = run({"visemes", "--phones"});
    EXPECT_EQ(noValue.status, kExitBadInput);
    EXPECT_THAT(noValue.err, HasSubstr("rosto visemes: --phones: 1 required FILE missing"));
    const auto misspelt = run({"visemes", "--phnoes", "x"});
    EXPECT_EQ(misspelt.status, kExitBadInput);
    EXPECT_THAT(misspelt.err, HasSubstr("not expected: x --phnoes (see 'rosto visemes --help')"));
    EXPECT_EQ(misspelt.out, "");
    EXPECT_THAT(run({"visemes", "--phones", "/no/such/file"}).err,
                HasSubstr("/no/such/file: cannot open file"));
    EXPECT_THAT(run({"frobnicate"}).err, HasSubstr("unknown command 'frobnicate'"));
    EXPECT_EQ(run({}).status, kExitBadInput);
}

TEST(CliVisemes, BrokenTablesFileExits2NamingIt) {
    const auto r =
        run({"visemes", "--phones", "-", "--tables", dataFile("bad_duration.phones")}, "p 10\n");
    EXPECT_EQ(r.status, kExitBadInput);
    EXPECT_THAT(r.err, HasSubstr("bad_duration.phones:1: expected 'format 1'"));
}

TEST(CliDemo, SpeaksTheGreetingAndExplainsItsVisemes) {
    const auto r = run({"demo"});
    ASSERT_EQ(r.status, kExitOk) << r.err;
    EXPECT_THAT(r.out,
                HasSubstr("\"Olá, bom dia! Em que posso ajudar?\" spoken by eSpeak NG (pt-br)"));
    // "dia": dʒ before i is the protruded ʃ posture, as a single onset after "bom"
    EXPECT_THAT(r.out, HasSubstr("\tdʒ\tʃ1\t14\tU\tI\tonset\n"));
    // "que posso": Brazilian "que" is [kɪ], so p sees (I, U): p1
    EXPECT_THAT(r.out, HasSubstr("\tp\tp1\t2\tI\tU\tonset\n"));
}

TEST(CliDemo, RefusesToWriteIntoAFolderThatIsNotEmpty) {
    test::TempDir dir;
    const auto mine = dir.path() / "notes.txt";
    std::ofstream(mine) << "minhas notas";
    const auto r = run({"demo", "--out", dir.path().string()});
    EXPECT_EQ(r.status, kExitBadInput);
    EXPECT_THAT(r.err, HasSubstr(dir.path().string() +
                                 ": demo: the folder is not empty; refusing to write into it "
                                 "(use --force)"));
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()),
                            std::filesystem::directory_iterator()),
              1);  // nothing added
    std::ifstream in(mine);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "minhas notas");
}

TEST(Cli, HelpListsEveryCommandAndEachHasItsOwn) {
    const auto help = run({"help"});
    EXPECT_EQ(help.status, kExitOk);
    EXPECT_THAT(help.out, HasSubstr("Usage: rosto [OPTIONS] SUBCOMMAND"));
    EXPECT_EQ(run({"--help"}).out, help.out);
    for (const std::string name :
         {"demo", "visemes", "phones", "say", "normalize", "make-presenter", "render", "version"}) {
        EXPECT_THAT(help.out, HasSubstr("\n  " + name + " ")) << name;
        const auto own = run({name, "--help"});
        EXPECT_EQ(own.status, kExitOk) << name;
        EXPECT_THAT(own.out, HasSubstr("Usage: rosto " + name + " [OPTIONS]")) << name;
        EXPECT_EQ(run({"help", name}).out, own.out) << name;
    }
    EXPECT_THAT(run({"render", "--help"}).out, HasSubstr("--contact-sheet FILE.png"));
    // no command at all: the usage, on standard error, as bad input
    const auto none = run({});
    EXPECT_EQ(none.status, kExitBadInput);
    EXPECT_EQ(none.err, help.out);
}

TEST(Cli, VersionIsTheProjectsVersion) {
    const auto version = run({"version"});
    EXPECT_EQ(version.status, kExitOk);
    EXPECT_TRUE(std::regex_match(version.out, std::regex("rosto [0-9]+\\.[0-9]+\\.[0-9]+\n")))
        << version.out;
    EXPECT_EQ(run({"--version"}).out, version.out);
}

}  // namespace
}  // namespace rosto::cli
