// The table of input kinds: one row per kind, in the enum's order, and facts that agree with
// the engine's own parsing of an answer.

#include "rosto/dialogue/input_kind.hpp"

#include <gtest/gtest.h>

#include "input.hpp"
#include "rosto/dialogue/engine.hpp"

namespace rosto::dialogue {
namespace {

const InputKind kEveryKind[] = {InputKind::Digits,     InputKind::Cpf,   InputKind::Date,
                                InputKind::DayOfMonth, InputKind::YesNo, InputKind::Code,
                                InputKind::Money};

Ask askOf(InputKind kind, int length = 0) {
    Ask a;
    a.kind = kind;
    a.length = length;
    return a;
}

TEST(InputKindTable, EachKindHasItsOwnRowAndItsNameReadsBack) {
    for (const InputKind kind : kEveryKind) {
        EXPECT_EQ(rowOf(kind).kind, kind) << nameOf(kind);
        EXPECT_EQ(inputKindNamed(nameOf(kind)), kind);
    }
    EXPECT_FALSE(inputKindNamed("dinheiro")) << "a Portuguese name is a hint, not a kind";
}

TEST(InputKindTable, TheDemoAnswerOfEveryKindIsOneTheEngineAccepts) {
    for (const InputKind kind : kEveryKind) {
        const int length = rowOf(kind).lengthFromAsk ? 6 : 0;
        const Ask ask = askOf(kind, length);
        const std::string answer = demoAnswerOf(ask);
        EXPECT_TRUE(parseInput(ask, answer)) << nameOf(kind) << ": " << answer;
        EXPECT_GE(answer.size(), shortestAnswerOf(ask)) << nameOf(kind);
        const int places = placesOf({kind, length, false, {}, {}});
        if (places > 0 && kind != InputKind::DayOfMonth) {
            EXPECT_EQ(answer.size(), static_cast<size_t>(places)) << nameOf(kind);
        }
    }
    Ask range = askOf(InputKind::Digits);
    range.min = 5;
    range.max = 200;
    EXPECT_TRUE(parseInput(range, demoAnswerOf(range))) << demoAnswerOf(range);
}

TEST(InputKindTable, AMaskHasAPlaceForEachCharacterOfTheAnswer) {
    for (const InputKind kind : kEveryKind) {
        const InputRequest input{kind, rowOf(kind).lengthFromAsk ? 6 : 0, false, {}, {}};
        const std::string mask = maskOf(input);
        if (mask.empty()) {
            continue;
        }
        EXPECT_EQ(std::count(mask.begin(), mask.end(), '_'), placesOf(input)) << mask;
    }
    EXPECT_EQ(inMask("___.___.___-__", "52998224725"), "529.982.247-25");
    EXPECT_EQ(inMask("__/__/____", "1812"), "18/12");
}

TEST(InputKindTable, OnlyTheFormatsThatCanWriteAKindAreAllowed) {
    EXPECT_TRUE(formatFits(Format::Money, InputKind::Digits));
    EXPECT_FALSE(formatFits(Format::Money, InputKind::Cpf));
    EXPECT_TRUE(formatFits(Format::DayMonth, InputKind::Date));
    EXPECT_FALSE(formatFits(Format::Time, InputKind::Date));
    for (const InputKind kind : kEveryKind) {
        EXPECT_TRUE(formatFits(Format::Plain, kind)) << nameOf(kind);
        EXPECT_FALSE(formatFits(Format::List, kind)) << nameOf(kind);
    }
}

}  // namespace
}  // namespace rosto::dialogue
