#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rosto/core/error.hpp"
#include "rosto/synth/transcription.hpp"

namespace rosto::synth {
namespace {

using ::testing::HasSubstr;

core::InputError errorOf(const std::string& content) {
    try {
        parsePlainPhones(content, "in.phones");
    } catch (const core::InputError& e) {
        return e;
    }
    ADD_FAILURE() << "no error for: " << content;
    return core::InputError("none");
}

TEST(PlainPhones, ReadsPhonesBackToBack) {
    const auto t = parsePlainPhones("# 100\np 60\na 85.5\n", "in.phones");
    ASSERT_EQ(t.phones.size(), 3u);
    EXPECT_EQ(t.phones[0].symbol, "#");
    EXPECT_DOUBLE_EQ(t.phones[1].startMs, 100);
    EXPECT_DOUBLE_EQ(t.phones[1].durationMs, 60);
    EXPECT_DOUBLE_EQ(t.phones[2].startMs, 160);
    EXPECT_DOUBLE_EQ(t.phones[2].durationMs, 85.5);
    EXPECT_DOUBLE_EQ(t.endMs(), 245.5);
    EXPECT_EQ(t.phones[2].line, 3);
}

TEST(PlainPhones, IgnoresBlankLinesAndAcceptsTabsAndZero) {
    const auto t = parsePlainPhones("\n  \np\t0\n\n\ta   12\n", "in.phones");
    ASSERT_EQ(t.phones.size(), 2u);
    EXPECT_EQ(t.phones[0].line, 3);
    EXPECT_DOUBLE_EQ(t.phones[0].durationMs, 0);
    EXPECT_EQ(t.phones[1].line, 5);
}

TEST(PlainPhones, ReadsCrlfFiles) {
    const auto t = parsePlainPhones("p 60\r\na 80\r\n\r\n", "in.phones");
    ASSERT_EQ(t.phones.size(), 2u);
    EXPECT_EQ(t.phones[1].symbol, "a");
    EXPECT_DOUBLE_EQ(t.phones[1].durationMs, 80);
}

TEST(PlainPhones, ReadsUtf8WithBom) {
    const auto t = parsePlainPhones("\xEF\xBB\xBF\xCA\x83 60\n", "in.phones");
    EXPECT_EQ(t.phones[0].symbol, "ʃ");
}

TEST(PlainPhones, OneFieldIsAnError) {
    const auto e = errorOf("p 60\na\n");
    EXPECT_EQ(e.line(), 2);
    EXPECT_THAT(e.what(),
                HasSubstr("in.phones:2: expected 'PHONE DURATION_MS' (two fields), found 1 field"));
}

TEST(PlainPhones, ThreeFieldsIsAnError) {
    const auto e = errorOf("p 60 70\n");
    EXPECT_EQ(e.line(), 1);
    EXPECT_THAT(e.what(), HasSubstr("found 3 fields"));
}

TEST(PlainPhones, BadDurations) {
    EXPECT_THAT(errorOf("p abc\n").what(), HasSubstr("in.phones:1: bad duration 'abc'"));
    EXPECT_THAT(errorOf("p 60\na -5\n").what(), HasSubstr("in.phones:2: bad duration '-5'"));
    EXPECT_THAT(errorOf("p 60\na -5\n").what(), HasSubstr("must be >= 0"));
    EXPECT_THAT(errorOf("a 1,5\n").what(), HasSubstr("not a comma"));
    EXPECT_THAT(errorOf("a nan\n").what(), HasSubstr("bad duration 'nan'"));
    EXPECT_THAT(errorOf("a 1e400\n").what(), HasSubstr("bad duration"));
    EXPECT_THAT(errorOf("a 60ms\n").what(), HasSubstr("bad duration '60ms'"));
}

// Absurd durations are refused where they are read: one that fills a disk with frames, and
// durations that sum past any real utterance (or past the double range).
TEST(PlainPhones, DurationsPastTheLongestTranscriptionAreRefused) {
    EXPECT_THAT(errorOf("a 100000000000000000000\n").what(),
                HasSubstr("in.phones:1: the phone ends at 100000000000000000000 ms, past the "
                          "longest transcription this program reads (1800000 ms, 30 minutes)"));
    EXPECT_THAT(errorOf("a 1799999\nb 2\n").what(),
                HasSubstr("in.phones:2: the phone ends at 1800001 ms"));
    EXPECT_THAT(errorOf("a 1000000\nb 900000\n").what(), HasSubstr("in.phones:2: the phone ends"));
    EXPECT_NO_THROW(parsePlainPhones("a 1000000\nb 800000\n", "in.phones")) << "30 min exactly";
}

TEST(PlainPhones, MoreThanTheMostPhonesIsRefusedAtTheFirstOneTooMany) {
    std::string many;
    for (int i = 0; i < 100000; ++i) {
        many += "a 1\n";
    }
    EXPECT_NO_THROW(parsePlainPhones(many, "in.phones")) << "100 000 phones exactly";
    EXPECT_THAT(errorOf(many + "a 1\n").what(),
                HasSubstr("in.phones:100001: more than 100000 phones"));
}

TEST(PlainPhones, EmptyFileIsAnError) {
    EXPECT_THAT(errorOf("").what(), HasSubstr("in.phones: no phones"));
    EXPECT_THAT(errorOf("\n \r\n").what(), HasSubstr("no phones"));
}

TEST(PlainPhones, InvalidUtf8NamesTheLine) {
    const auto e = errorOf("p 60\n\xC3( 20\n");
    EXPECT_EQ(e.line(), 2);
    EXPECT_THAT(e.what(), HasSubstr("invalid UTF-8"));
}

}  // namespace
}  // namespace rosto::synth
