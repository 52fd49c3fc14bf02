#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rosto/core/error.hpp"
#include "rosto/core/utf8.hpp"
#include "rosto/synth/transcription.hpp"

namespace rosto::synth {
namespace {

using ::testing::HasSubstr;

// What Praat writes with "Save as text file" (long format), two tiers.
const std::string kLong = R"(File type = "ooTextFile"
Object class = "TextGrid"

xmin = 0 
xmax = 0.5 
tiers? <exists> 
size = 2 
item []: 
    item [1]:
        class = "IntervalTier" 
        name = "words" 
        xmin = 0 
        xmax = 0.5 
        intervals: size = 1 
        intervals [1]:
            xmin = 0 
            xmax = 0.5 
            text = "pá" 
    item [2]:
        class = "IntervalTier" 
        name = "phones" 
        xmin = 0 
        xmax = 0.5 
        intervals: size = 3 
        intervals [1]:
            xmin = 0 
            xmax = 0.1 
            text = "" 
        intervals [2]:
            xmin = 0.1 
            xmax = 0.25 
            text = "p" 
        intervals [3]:
            xmin = 0.25 
            xmax = 0.5 
            text = "a" 
)";

// The same grid in the short format ("Save as short text file").
const std::string kShort = R"(File type = "ooTextFile"
Object class = "TextGrid"

0
0.5
<exists>
2
"IntervalTier"
"words"
0
0.5
1
0
0.5
"pá"
"IntervalTier"
"phones"
0
0.5
3
0
0.1
""
0.1
0.25
"p"
0.25
0.5
"a"
)";

core::InputError errorOf(const std::string& content) {
    try {
        parseTextGrid(content, "in.TextGrid");
    } catch (const core::InputError& e) {
        return e;
    }
    ADD_FAILURE() << "no error";
    return core::InputError("none");
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
}

void expectPhonesTier(const Transcription& t) {
    ASSERT_EQ(t.phones.size(), 3u);
    EXPECT_EQ(t.phones[0].symbol, "#");  // empty label is silence
    EXPECT_DOUBLE_EQ(t.phones[0].durationMs, 100);
    EXPECT_EQ(t.phones[1].symbol, "p");
    EXPECT_DOUBLE_EQ(t.phones[1].startMs, 100);
    EXPECT_DOUBLE_EQ(t.phones[1].durationMs, 150);
    EXPECT_EQ(t.phones[2].symbol, "a");
    EXPECT_DOUBLE_EQ(t.phones[2].startMs, 250);
    EXPECT_DOUBLE_EQ(t.endMs(), 500);
}

TEST(TextGrid, LongFormatPicksThePhonesTier) {
    const auto t = parseTextGrid(kLong, "in.TextGrid");
    expectPhonesTier(t);
    EXPECT_EQ(t.phones[2].line, 36);
}

TEST(TextGrid, ShortFormatPicksThePhonesTier) {
    expectPhonesTier(parseTextGrid(kShort, "in.TextGrid"));
}

TEST(TextGrid, CrlfFile) {
    std::string crlf;
    for (const char c : kLong) {
        crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    }
    const auto t = parseTextGrid(crlf, "in.TextGrid");
    expectPhonesTier(t);
    EXPECT_EQ(t.phones[2].line, 36);
}

TEST(TextGrid, Utf16LittleEndianWithBom) {
    // Praat saves a TextGrid containing IPA as UTF-16.
    const std::string utf8 = replaced(kShort, "\"p\"", "\"ʃ\"");
    std::string utf16 = "\xFF\xFE";
    for (const char c : utf8) {
        const auto u = static_cast<unsigned char>(c);
        if (u < 0x80) {
            utf16 += c;
            utf16 += '\0';
        } else if (u == 0xCA) {
            continue;  // first byte of ʃ (U+0283): written as one unit below
        } else if (u == 0x83) {
            utf16 += '\x83';
            utf16 += '\x02';
        } else if (u == 0xC3) {
            continue;  // á (U+00E1)
        } else if (u == 0xA1) {
            utf16 += '\xE1';
            utf16 += '\0';
        }
    }
    const auto t = parseTextGrid(utf16, "in.TextGrid");
    ASSERT_EQ(t.phones.size(), 3u);
    EXPECT_EQ(t.phones[1].symbol, "ʃ");
}

// Big-endian UTF-16 with its byte-order mark (some editors save it so), with a character outside
// the BMP in a label as a surrogate pair.
TEST(TextGrid, Utf16BigEndianWithBom) {
    const std::string utf8 = replaced(replaced(kShort, "\"p\"", "\"ʃ\""), "\"a\"", "\"a𝄞\"");
    std::string utf16 = "\xFE\xFF";
    const auto unit = [&](uint32_t u) {
        utf16 += static_cast<char>(u >> 8);
        utf16 += static_cast<char>(u & 0xFF);
    };
    for (const int32_t cp : core::utf8::decodeAll(utf8)) {
        if (cp >= 0x10000) {
            unit(0xD800 + ((static_cast<uint32_t>(cp) - 0x10000) >> 10));
            unit(0xDC00 + ((static_cast<uint32_t>(cp) - 0x10000) & 0x3FF));
        } else {
            unit(static_cast<uint32_t>(cp));
        }
    }
    const auto t = parseTextGrid(utf16, "in.TextGrid");
    ASSERT_EQ(t.phones.size(), 3u);
    EXPECT_EQ(t.phones[1].symbol, "ʃ");
    EXPECT_EQ(t.phones[2].symbol, "a𝄞");
    EXPECT_DOUBLE_EQ(t.endMs(), 500);
}

TEST(TextGrid, TierNamedPhoneAnyCase) {
    const auto text = replaced(kLong, "name = \"phones\"", "name = \"Phone\"");
    expectPhonesTier(parseTextGrid(text, "in.TextGrid"));
}

TEST(TextGrid, FallsBackToFirstIntervalTier) {
    const auto text = replaced(kLong, "name = \"phones\"", "name = \"segments\"");
    const auto t = parseTextGrid(text, "in.TextGrid");
    ASSERT_EQ(t.phones.size(), 1u);
    EXPECT_EQ(t.phones[0].symbol, "pá");  // the words tier, which comes first
}

TEST(TextGrid, EscapedQuotesAndCommentsAndWhitespaceInLabels) {
    auto text = replaced(kShort, "\"p\"", "\"  p \"  ! a comment with \"quotes\"");
    text = replaced(text, "\"pá\"", "\"say \"\"pá\"\"\"");
    const auto t = parseTextGrid(text, "in.TextGrid");
    EXPECT_EQ(t.phones[1].symbol, "p");
}

TEST(TextGrid, PhonesTierThatIsAPointTierIsAnError) {
    const std::string points = R"(File type = "ooTextFile"
Object class = "TextGrid"
0
1
<exists>
1
"TextTier"
"phones"
0
1
1
0.5
"p"
)";
    const auto e = errorOf(points);
    EXPECT_EQ(e.line(), 8);
    EXPECT_THAT(e.what(), HasSubstr("is a point tier"));
}

TEST(TextGrid, NoIntervalTierIsAMissingTier) {
    EXPECT_THAT(
        errorOf("File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n0\n1\n<absent>\n").what(),
        HasSubstr("missing tier"));
    EXPECT_THAT(
        errorOf("File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n0\n1\n<exists>\n0\n")
            .what(),
        HasSubstr("missing tier"));
}

TEST(TextGrid, NotATextGrid) {
    EXPECT_THAT(errorOf("p 60\na 80\n").what(), HasSubstr("expected the file type \"ooTextFile\""));
    EXPECT_THAT(errorOf(replaced(kShort, "\"TextGrid\"", "\"Sound\"")).what(),
                HasSubstr("in.TextGrid:2: object class is \"Sound\""));
    EXPECT_THAT(errorOf("").what(), HasSubstr("found end of file"));
}

TEST(TextGrid, TruncatedFileNamesWhatIsMissing) {
    const auto text = kShort.substr(0, kShort.rfind("0.5"));
    const auto e = errorOf(text);
    EXPECT_THAT(e.what(), HasSubstr("expected the end time of interval 3 in tier \"phones\""));
    EXPECT_THAT(e.what(), HasSubstr("found end of file"));
}

TEST(TextGrid, MalformedNumber) {
    const auto e = errorOf(replaced(kLong, "xmax = 0.25", "xmax = 0.2.5"));
    EXPECT_EQ(e.line(), 31);
    EXPECT_THAT(e.what(), HasSubstr("malformed number '0.2.5'"));
}

TEST(TextGrid, UnterminatedString) {
    const auto e = errorOf(replaced(kLong, "text = \"a\"", "text = \"a"));
    EXPECT_EQ(e.line(), 36);
    EXPECT_THAT(e.what(), HasSubstr("never closed"));
}

TEST(TextGrid, GapBetweenIntervals) {
    const auto e = errorOf(replaced(kLong, "xmin = 0.25 ", "xmin = 0.3 "));
    EXPECT_EQ(e.line(), 34);
    EXPECT_THAT(e.what(), HasSubstr("starts at 300 ms but the previous one ends at 250 ms"));
}

TEST(TextGrid, IntervalEndingBeforeItStarts) {
    auto text = replaced(kLong, "xmin = 0.25 \n            xmax = 0.5",
                         "xmin = 0.25 \n            xmax = 0.2");
    const auto e = errorOf(text);
    EXPECT_THAT(e.what(), HasSubstr("ends (200 ms) before it starts (250 ms)"));
}

TEST(TextGrid, TimesPastTheLongestTranscriptionAreRefused) {
    auto text = replaced(kLong, "xmin = 0.25 \n            xmax = 0.5",
                         "xmin = 0.25 \n            xmax = 1.7e308");
    EXPECT_THAT(errorOf(text).what(),
                HasSubstr("the phone ends at a time beyond any number of ms, past the longest "
                          "transcription this program reads (1800000 ms"));
}

TEST(TextGrid, NegativeOrFractionalCounts) {
    EXPECT_THAT(errorOf(replaced(kLong, "size = 2", "size = -1")).what(),
                HasSubstr("whole number >= 0"));
    EXPECT_THAT(errorOf(replaced(kLong, "intervals: size = 3", "intervals: size = 2.5")).what(),
                HasSubstr("whole number >= 0, found 2.5"));
}

TEST(TextGrid, EmptyPhonesTier) {
    const std::string empty = R"(File type = "ooTextFile"
Object class = "TextGrid"
0
1
<exists>
1
"IntervalTier"
"phones"
0
1
0
)";
    EXPECT_THAT(errorOf(empty).what(), HasSubstr("tier \"phones\" has no intervals"));
}

}  // namespace
}  // namespace rosto::synth
