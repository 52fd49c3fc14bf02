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

}  // namespace
}  // namespace rosto::core::text
