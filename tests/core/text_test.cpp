#include "rosto/core/text.hpp"

#include <gtest/gtest.h>

#include "rosto/core/error.hpp"

namespace rosto::core::text {
namespace {

TEST(SplitLines, HandlesLfCrlfAndCr) {
    const auto lines = splitLines("a\r\nb\nc\rd");
    ASSERT_EQ(lines.size(), 4u);
    EXPECT_EQ(lines[0].text, "a");
    EXPECT_EQ(lines[1].text, "b");
    EXPECT_EQ(lines[2].text, "c");
    EXPECT_EQ(lines[3].text, "d");
    EXPECT_EQ(lines[3].number, 4);
}

TEST(ParseDecimal, AcceptsIntegersAndDecimalsOnly) {
    EXPECT_EQ(parseDecimal("85"), 85.0);
    EXPECT_EQ(parseDecimal("85.5"), 85.5);
    EXPECT_EQ(parseDecimal("0"), 0.0);
    for (const char* bad :
         {"", "-1", "+1", "1,5", "1e3", "inf", "nan", ".5", "5.", "1.2.3", " 1", "0x10"}) {
        EXPECT_FALSE(parseDecimal(bad).has_value()) << bad;
    }
}

TEST(DecodeTextFile, ConvertsUtf16WithBom) {
    // "ʃ\n" in UTF-16 LE and BE
    EXPECT_EQ(decodeTextFile(std::string("\xFF\xFE\x83\x02\x0A\x00", 6), "f"), "\xCA\x83\n");
    EXPECT_EQ(decodeTextFile(std::string("\xFE\xFF\x02\x83\x00\x0A", 6), "f"), "\xCA\x83\n");
    EXPECT_EQ(decodeTextFile("\xEF\xBB\xBFp 10", "f"), "p 10");
}

TEST(DecodeTextFile, RejectsInvalidUtf8WithLine) {
    try {
        decodeTextFile("p 10\na\xFF 20\n", "x.phones");
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), 2);
        EXPECT_NE(std::string(e.what()).find("x.phones:2: invalid UTF-8"), std::string::npos)
            << e.what();
    }
}

TEST(FormatMs, TrimsTrailingZeros) {
    EXPECT_EQ(formatMs(85), "85");
    EXPECT_EQ(formatMs(85.5), "85.5");
    EXPECT_EQ(formatMs(499.9999999), "500");
    EXPECT_EQ(formatMs(0.125), "0.125");
}

// What input may put in a message: no escape sequence reaches the terminal, NUL and broken UTF-8
// are shown as bytes, accents stay, and a long symbol is cut.
TEST(Echoed, EscapesControlsAndCutsLongInput) {
    EXPECT_EQ(echoed("olá"), "'olá'");
    EXPECT_EQ(echoed(std::string("a\x1b[2Jb\0c", 8)), "'a\\x1b[2Jb\\x00c'");
    EXPECT_EQ(echoed("\xff\xfe"), "'\\xff\\xfe'");
    EXPECT_EQ(echoed("tab\there"), "'tab\\x09here'");
    EXPECT_EQ(echoed(std::string(2'000'000, 'x')), "'" + std::string(60, 'x') + "…'");
    EXPECT_EQ(echoed("çççç", 2), "'çç…'") << "cut by characters, not inside one";
}

TEST(Printable, KeepsLinesAndTabsAndCutsEachLine) {
    EXPECT_EQ(printable("base: 2 problems:\n  a\x07\n\tb"), "base: 2 problems:\n  a\\x07\n\tb");
    EXPECT_EQ(printable(std::string(1000, 'y') + "\nz"), std::string(400, 'y') + "…\nz");
}

TEST(OneLine, ARecordIsOneLineWithoutEscapesOrTurnedText) {
    EXPECT_EQ(oneLine("a\nrosto: kiosk: x\r\t\x1b[31m"),
              "a\\x0arosto: kiosk: x\\x0d\\x09\\x1b[31m");
    EXPECT_EQ(oneLine("abc\u202edef\u200b"), "abc\\u202edef\\u200b");
    EXPECT_EQ(oneLine("Conceição"), "Conceição");
    EXPECT_EQ(oneLine(std::string(500, 'x'), 10), std::string(10, 'x') + "…");
}

TEST(CleanedForShow, OnlyWhatACustomerCanSeeIsKept) {
    EXPECT_EQ(cleanedForShow(std::string("pad\0aria", 8)), "padaria");
    EXPECT_EQ(cleanedForShow("\x1b[31mR$ 5\u202e\u2066\ufeff"), "[31mR$ 5");
    EXPECT_EQ(cleanedForShow("S\xffão \xc3"), "São ");
    EXPECT_EQ(cleanedForShow("João — 5º"), "João — 5º");
}

}  // namespace
}  // namespace rosto::core::text
