#include "rosto/core/utf8.hpp"

#include <gtest/gtest.h>

namespace rosto::core::utf8 {
namespace {

TEST(Utf8, DecodesEveryLengthAndAdvances) {
    const std::string s = "a\xC3\xA7\xE2\x82\xAC\xF0\x9F\x98\x80";  // a ç € 😀
    size_t i = 0;
    EXPECT_EQ(decodeOne(s, i), 'a');
    EXPECT_EQ(i, 1u);
    EXPECT_EQ(decodeOne(s, i), 0xE7);
    EXPECT_EQ(i, 3u);
    EXPECT_EQ(decodeOne(s, i), 0x20AC);
    EXPECT_EQ(i, 6u);
    EXPECT_EQ(decodeOne(s, i), 0x1F600);
    EXPECT_EQ(i, 10u);
}

TEST(Utf8, RefusesOverlongSurrogatesTruncatedAndStrayBytes) {
    for (const std::string& bad :
         {std::string("\xC0\xAF"), std::string("\xED\xA0\x80"), std::string("\xE2\x82"),
          std::string("\x80"), std::string("\xF4\x90\x80\x80")}) {
        size_t i = 0;
        EXPECT_EQ(decodeOne(bad, i), -1) << bad.size();
        EXPECT_EQ(i, 0u);
    }
}

TEST(Utf8, AppendIsTheInverseOfDecode) {
    for (const uint32_t cp : {0x41u, 0xE3u, 0x2C8u, 0x20ACu, 0x1F600u, 0x10FFFFu}) {
        std::string s;
        append(s, cp);
        size_t i = 0;
        EXPECT_EQ(decodeOne(s, i), static_cast<int32_t>(cp));
        EXPECT_EQ(i, s.size());
    }
}

TEST(Utf8, DecodeAllSkipsInvalidBytes) {
    EXPECT_EQ(decodeAll("a\xFF"
                        "b"),
              (std::vector<int32_t>{'a', 'b'}));
}

TEST(Utf8, CountsFindsAndNeverSplitsACharacter) {
    const std::string s = "Olá, João";  // á and ã are two bytes each
    EXPECT_EQ(countCodePoints(s), 9u);
    EXPECT_EQ(byteOfCodePoint(s, 3), 4u) << "the comma after á";
    EXPECT_EQ(byteOfCodePoint(s, 9), s.size());
    EXPECT_EQ(startOfCodePoint(s, 3), 2u) << "inside á: back to its first byte";
    EXPECT_EQ(startOfCodePoint(s, 4), 4u);
    EXPECT_EQ(countCodePoints(""), 0u);
}

}  // namespace
}  // namespace rosto::core::utf8
