// Checks the shipped tables (config/phonetics/pt-br.visemes) against docs/visemes.md, typed in here
// independently, and the loader's validation of a broken file.

#include "rosto/synth/phonetic_tables.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rosto/synth/phone_symbol.hpp"

#include <map>

#include "rosto/core/error.hpp"
#include "rosto/core/text.hpp"
#include "synth/helpers.hpp"

namespace rosto::synth {
namespace {

using test::shippedTables;
using test::visemesOf;

// docs/visemes.md §2, canonical order 1..34.
const std::vector<std::string> kCanonicalOrder = {
    "#",  "p1", "p2", "f1", "f2", "t1", "t2", "s1", "s2", "l1", "l2", "l3",
    "l4", "ʃ1", "ʃ2", "ʎ1", "ʎ2", "ʎ3", "k1", "k2", "k3", "ɾ1", "ɾ2", "i1",
    "i2", "a",  "u",  "ɪ",  "ɐ",  "ʊ",  "e",  "ɛ",  "ɔ",  "o"};

TEST(ShippedTables, HaveThe34VisemesInCanonicalOrder) {
    const auto& visemes = shippedTables().visemes();
    ASSERT_EQ(visemes.size(), 34u);
    int consonants = 0;
    int vowels = 0;
    for (size_t i = 0; i < kCanonicalOrder.size(); ++i) {
        const auto id = shippedTables().findViseme(kCanonicalOrder[i]);
        ASSERT_TRUE(id.has_value()) << kCanonicalOrder[i];
        EXPECT_EQ(visemes[*id].index, static_cast<int>(i + 1)) << kCanonicalOrder[i];
        consonants += visemes[*id].visemeClass == VisemeClass::Consonant;
        vowels += visemes[*id].visemeClass == VisemeClass::Vowel;
    }
    EXPECT_EQ(consonants, 22);
    EXPECT_EQ(vowels, 11);
    EXPECT_EQ(visemes[shippedTables().restViseme()].index, 1);
}

// docs/visemes.md §1 (with its extensions): phone → group representative.
const std::map<std::string, std::vector<std::string>> kGroups = {
    {"p", {"p", "b", "m"}}, {"f", {"f", "v"}},      {"t", {"t", "d", "n"}},
    {"s", {"s", "z"}},      {"l", {"l"}},           {"ʃ", {"ʃ", "ʒ", "tʃ", "dʒ"}},
    {"ʎ", {"ʎ", "ɲ"}},      {"k", {"k", "g", "ŋ"}}, {"ɾ", {"ɾ", "x", "r", "ʁ", "χ", "h", "ɣ"}},
    {"i", {"i", "ĩ"}},      {"e", {"e", "ẽ"}},      {"ɛ", {"ɛ"}},
    {"a", {"a", "ɐ̃"}},      {"ɐ", {"ɐ"}},           {"o", {"o", "õ"}},
    {"u", {"u", "ũ"}},      {"ɔ", {"ɔ"}},           {"ɪ", {"ɪ", "j", "ĩ̯"}},
    {"ʊ", {"ʊ", "w", "w̃"}},
};

TEST(ShippedTables, MapEveryPhoneToItsHomophemeGroup) {
    const auto& tables = shippedTables();
    for (const auto& [representative, members] : kGroups) {
        for (const auto& phone : members) {
            const auto id = tables.findPhone(phone);
            ASSERT_TRUE(id.has_value()) << phone;
            EXPECT_EQ(tables.groupOf(*id).representative, normalizePhoneSymbol(representative))
                << phone;
        }
    }
}

// docs/visemes.md §3.2: rows # I A U, columns I A U.
const std::map<std::string, std::vector<std::string>> kGrids = {
    {"p", {"p1 p1 p2", "p1 p1 p1", "p1 p1 p1", "p2 p1 p2"}},
    {"f", {"f1 f1 f2", "f1 f1 f1", "f1 f1 f2", "f2 f2 f2"}},
    {"t", {"t1 t2 t1", "t1 t1 t1", "t1 t2 t1", "t1 t1 t1"}},
    {"s", {"s1 s1 s2", "s1 s1 s2", "s1 s1 s2", "s2 s2 s2"}},
    {"l", {"l1 l2 l3", "l1 l2 l4", "l2 l2 l1", "l1 l1 l4"}},
    {"ʃ", {"ʃ1 ʃ1 ʃ2", "ʃ1 ʃ1 ʃ1", "ʃ1 ʃ1 ʃ1", "ʃ1 ʃ1 ʃ2"}},
    {"ʎ", {"ʎ1 ʎ1 ʎ2", "ʎ1 ʎ1 ʎ3", "ʎ1 ʎ1 ʎ3", "ʎ2 ʎ2 ʎ3"}},
    {"k", {"k1 k2 k3", "k1 k1 k3", "k1 k2 k3", "k1 k1 k3"}},
    {"ɾ", {"ɾ1 ɾ1 ɾ2", "ɾ1 ɾ1 ɾ2", "ɾ1 ɾ1 ɾ2", "ɾ2 ɾ1 ɾ2"}},
};

// Every cell, for every member of the group, through the whole pipeline: "L C R" with L, R
// the plain vowels i, a, u (or the utterance start for '#').
TEST(ConsonantGrids, EveryCellForEveryMemberMatchesTheSpec) {
    const char* leftVowel[] = {"", "i", "a", "u"};
    const char* rightVowel[] = {"i", "a", "u"};
    int checked = 0;
    for (const auto& [group, rows] : kGrids) {
        for (size_t row = 0; row < 4; ++row) {
            std::istringstream cells(rows[row]);
            for (size_t col = 0; col < 3; ++col) {
                std::string expected;
                cells >> expected;
                for (const auto& member : kGroups.at(group)) {
                    const std::string input =
                        std::string(leftVowel[row]) + " " + member + " " + rightVowel[col];
                    const auto visemes = visemesOf(input);
                    const std::string got = visemes[row == 0 ? 0 : 1];
                    EXPECT_EQ(got, expected)
                        << "grid " << group << " row "
                        << "#IAU"[row] << " column "
                        << "IAU"[col] << " phone " << member << " (" << input << ")";
                    ++checked;
                }
            }
        }
    }
    EXPECT_EQ(checked, 12 * 27);  // 27 consonant phones in 9 groups
}

// docs/visemes.md §3.1: the extreme each vowel counts as, seen as the context letter of a
// consonant.
TEST(VowelExtremes, GiveTheSpecContextClass) {
    const std::map<std::string, char> kExtremeClass = {
        {"i", 'I'}, {"e", 'A'}, {"ɛ", 'A'}, {"a", 'A'}, {"ɐ", 'A'},
        {"o", 'U'}, {"u", 'U'}, {"ɔ", 'U'}, {"ɪ", 'I'}, {"ʊ", 'U'}};
    for (const auto& [representative, letter] : kExtremeClass) {
        for (const auto& vowel : kGroups.at(representative)) {
            const auto rows = test::rowsOf(vowel + " p " + vowel);
            EXPECT_EQ(rows[1].context, std::string(2, letter)) << vowel;
        }
    }
}

TEST(VowelVisemes, AreContextIndependentExceptI) {
    const std::map<std::string, std::string> kVowelViseme = {
        {"i", "i1"}, {"e", "e"}, {"ɛ", "ɛ"}, {"a", "a"}, {"ɐ", "ɐ"},
        {"o", "o"},  {"u", "u"}, {"ɔ", "ɔ"}, {"ɪ", "ɪ"}, {"ʊ", "ʊ"}};
    for (const auto& [representative, viseme] : kVowelViseme) {
        for (const auto& vowel : kGroups.at(representative)) {
            // alone, between labials, between alveolars: the same viseme (except [i], [ĩ])
            EXPECT_EQ(visemesOf(vowel)[0], viseme) << vowel;
            EXPECT_EQ(visemesOf("p " + vowel + " p")[1], viseme) << vowel;
            if (representative != "i") {
                EXPECT_EQ(visemesOf("t " + vowel + " d")[1], viseme) << vowel;
            }
        }
    }
}

TEST(VowelVisemes, IBetweenAlveolarsIsI2) {
    for (const char* left : {"t", "d", "n"}) {
        for (const char* right : {"t", "d", "n"}) {
            for (const char* vowel : {"i", "ĩ"}) {
                const std::string input =
                    std::string("a ") + left + " " + vowel + " " + right + " a";
                EXPECT_EQ(visemesOf(input)[2], "i2") << input;
            }
        }
    }
    EXPECT_EQ(visemesOf("a t i s a")[2], "i1");  // only one side alveolar
    EXPECT_EQ(visemesOf("a s i t a")[2], "i1");
    EXPECT_EQ(visemesOf("t i")[1], "i1");            // no consonant on the right
    EXPECT_EQ(visemesOf("t i # t")[1], "i1");        // a pause in between
    EXPECT_EQ(visemesOf("p a ɾ t i d ʊ")[4], "i2");  // "partido"
}

// Loader validation: each broken variant of the shipped file names the right line.
class BrokenTables : public ::testing::Test {
  protected:
    static int lineOf(const std::string& text, const std::string& needle) {
        const auto at = text.find(needle);
        EXPECT_NE(at, std::string::npos) << needle;
        return 1 + static_cast<int>(
                       std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
    }

    static std::string replaced(std::string text, const std::string& from, const std::string& to) {
        const auto at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return text.replace(at, from.size(), to);
    }

    // Parses `text` and returns the InputError it must raise.
    static core::InputError errorOf(const std::string& text) {
        try {
            PhoneticTables::parse(text, "tables.visemes");
        } catch (const core::InputError& e) {
            return e;
        }
        ADD_FAILURE() << "no error raised";
        return core::InputError("none");
    }

    void expectError(const std::string& text, int line, const std::string& fragment) {
        const core::InputError e = errorOf(text);
        EXPECT_EQ(e.source(), "tables.visemes");
        EXPECT_EQ(e.line(), line) << e.what();
        EXPECT_THAT(e.what(), ::testing::HasSubstr(fragment));
    }

    std::string original = test::readFile(test::shippedTablesPath());
};

TEST_F(BrokenTables, ShippedFileParses) {
    EXPECT_NO_THROW(PhoneticTables::parse(original, "x"));
}

// Issue 47: the visemes a lip reader needs (no blink starts over them) are the phonetician's, in
// [lip-reading]; without the section none is.
TEST_F(BrokenTables, LipReadingKeysAreTheTablesOwn) {
    const PhoneticTables shipped = PhoneticTables::parse(original, "x");
    for (const char* key : {"p1", "p2", "f1", "f2", "ʃ1", "u", "o"}) {
        EXPECT_TRUE(shipped.isLipReadingKey(*shipped.findViseme(key))) << key;
    }
    for (const char* other : {"#", "a", "i1", "t1", "k1", "e"}) {
        EXPECT_FALSE(shipped.isLipReadingKey(*shipped.findViseme(other))) << other;
    }
    EXPECT_FALSE(shipped.isLipReadingKey(-1));
    EXPECT_FALSE(shipped.isLipReadingKey(34));
    const std::string line = "p1 p2 f1 f2 ʃ1 ʃ2 u o ɔ ʊ";
    const PhoneticTables none =
        PhoneticTables::parse(replaced(replaced(original, line, ""), "[lip-reading]", ""), "x");
    EXPECT_FALSE(none.isLipReadingKey(*none.findViseme("p1")));
    expectError(replaced(original, line, "p1 p3"), lineOf(original, line),
                "unknown viseme 'p3' in [lip-reading]");
}

TEST_F(BrokenTables, UnsupportedFormatVersion) {
    const auto text = replaced(original, "format 1", "format 2");
    expectError(text, lineOf(text, "format 2"), "unsupported format version '2'");
}

TEST_F(BrokenTables, MissingFormatLine) {
    const auto text = replaced(original, "format 1", "");
    expectError(text, lineOf(text, "[visemes]"), "expected 'format 1' before the first section");
}

TEST_F(BrokenTables, BadVisemeClass) {
    const auto text = replaced(original, "7   t2   consonant", "7   t2   consonnant");
    expectError(text, lineOf(text, "consonnant"), "viseme class must be rest, consonant or vowel");
}

TEST_F(BrokenTables, DuplicateVisemeIndex) {
    const auto text = replaced(original, "8   s1", "7   s1");
    expectError(text, lineOf(text, "7   s1"), "viseme index 7 already used at line");
}

TEST_F(BrokenTables, GapInVisemeIndices) {
    const auto text = replaced(original, "34  o    vowel", "35  o    vowel");
    expectError(text, lineOf(text, "35  o"), "34 is missing");
}

TEST_F(BrokenTables, PhoneInTwoGroups) {
    const auto text = replaced(original, "f   consonant  f v", "f   consonant  f v b");
    expectError(text, lineOf(text, "f v b"), "phone 'b' is already in a group at line");
}

TEST_F(BrokenTables, UnknownGridViseme) {
    const auto text = replaced(original, "U   p2   p1   p2", "U   p2   p1   p9");
    expectError(text, lineOf(text, "p9"), "unknown viseme 'p9'");
}

TEST_F(BrokenTables, VowelVisemeInAConsonantGrid) {
    const auto text = replaced(original, "U   p2   p1   p2", "U   p2   p1   a");
    expectError(text, lineOf(text, "U   p2   p1   a"), "viseme 'a' is not a consonant viseme");
}

TEST_F(BrokenTables, GridRowWithMissingCell) {
    const auto text = replaced(original, "U   p2   p1   p2", "U   p2   p1");
    expectError(text, lineOf(text, "U   p2   p1\n"), "(4 fields), found 3");
}

TEST_F(BrokenTables, GridLacksARow) {
    const auto text = replaced(original, "U   p2   p1   p2", "");
    expectError(text, lineOf(text, "[grid p]"), "[grid p] lacks row 'U'");
}

TEST_F(BrokenTables, GroupWithoutGrid) {
    const auto text = replaced(original, "[grid ʎ]", "[grid l]");
    expectError(text, lineOf(text, "[grid l]\n#   ʎ1"), "section [grid l] appears twice");
}

TEST_F(BrokenTables, UnknownSection) {
    const auto text = replaced(original, "[grid k]", "[gird k]");
    expectError(text, lineOf(text, "[gird k]"), "unknown section [gird k]");
}

TEST_F(BrokenTables, UnusedViseme) {
    auto text = replaced(original, "#   ʎ1   ʎ1   ʎ2", "#   ʎ1   ʎ1   ʎ3");
    text = replaced(text, "U   ʎ2   ʎ2   ʎ3", "U   ʎ1   ʎ1   ʎ3");
    expectError(text, lineOf(text, "[visemes]"), "viseme 'ʎ2' is never chosen");
}

TEST_F(BrokenTables, AliasToUnknownPhone) {
    const auto text = replaced(original, "ʧ     tʃ", "ʧ     tx");
    expectError(text, lineOf(text, "ʧ     tx"), "alias target 'tx' is not a phone");
}

TEST_F(BrokenTables, VowelWithoutExtreme) {
    const auto text = replaced(original, "ɔ   ʊ       ; reconstructed", "");
    expectError(text, lineOf(text, "[extremes]"), "[extremes] has no row for vowel group 'ɔ'");
}

TEST_F(BrokenTables, MissingSyllableKey) {
    const auto text = replaced(original, "epenthetic-vowel  i", "");
    expectError(text, lineOf(text, "[syllables]"), "lacks 'epenthetic-vowel'");
}

TEST_F(BrokenTables, CodaPhoneThatIsAVowel) {
    const auto text = replaced(original, "coda-phones       s z", "coda-phones       a s z");
    expectError(text, lineOf(text, "coda-phones       a"), "coda-phones: 'a' is not a consonant");
}

TEST_F(BrokenTables, ChangedCellIsHonoured) {
    // The point of keeping tables as data: a phonetician's edit changes the output.
    const auto text = replaced(original, "A   l2   l2   l1", "A   l2   l2   l4");
    const auto tables = PhoneticTables::parse(text, "edited");
    const auto track = buildVisemeTrack(test::phonesOf("a l u"), tables);
    EXPECT_EQ(tables.visemes()[track.phones[1].viseme].name, "l4");
    EXPECT_EQ(visemesOf("a l u")[1], "l1");  // the shipped table keeps the source's cell
}

}  // namespace
}  // namespace rosto::synth
