// The eSpeak mnemonic → phone mapping as a pure function (no engine needed).

#include "rosto/espeak/espeak_phonemes.hpp"

#include <gtest/gtest.h>

#include "rosto/synth/phone_symbol.hpp"

#include <numeric>

#include "rosto/core/text.hpp"

namespace rosto::espeak {
namespace {

std::vector<std::pair<std::string, double>> phonesOf(const std::vector<RawPhoneme>& events,
                                                     double endMs,
                                                     std::vector<std::string>* warnings = nullptr) {
    const auto t = mapEspeakPhonemes(events, endMs, [&](const std::string& w) {
        if (warnings != nullptr) {
            warnings->push_back(w);
        }
    });
    std::vector<std::pair<std::string, double>> out;
    double clock = 0;
    for (const auto& p : t.phones) {
        EXPECT_DOUBLE_EQ(p.startMs, clock);
        clock += p.durationMs;
        out.emplace_back(p.symbol, p.durationMs);
        EXPECT_EQ(p.symbol, synth::normalizePhoneSymbol(p.symbol)) << "not in the tables' spelling";
    }
    EXPECT_NEAR(clock, endMs, 1e-9);
    return out;
}

using Phones = std::vector<std::pair<std::string, double>>;

TEST(EspeakPhonemes, DiphthongSplitsIntoVowelAndGlide) {
    // "foi": f oI
    EXPECT_EQ(phonesOf({{"f", 0}, {"oI", 80}}, 200), (Phones{{"f", 80}, {"o", 60}, {"ɪ", 60}}));
    EXPECT_EQ(phonesOf({{"&U~", 0}}, 100), (Phones{{"ɐ̃", 50}, {"ʊ", 50}}));
}

TEST(EspeakPhonemes, LJBeforeAVowelIsPalatalL) {
    // "filho": f i l j U — eSpeak gives the l j pair 0 ms and the next event the time
    EXPECT_EQ(phonesOf({{"f", 0}, {"i", 76}, {"l", 294}, {"j", 294}, {"U", 352}}, 389),
              (Phones{{"f", 76}, {"i", 218}, {"ʎ", 58}, {"ʊ", 37}}));
    // l j not before a vowel stays as it is
    EXPECT_EQ(phonesOf({{"l", 0}, {"j", 50}}, 100), (Phones{{"l", 50}, {"j", 50}}));
}

TEST(EspeakPhonemes, NasalCodaNasalisesTheVowelAndLendsItsTime) {
    // "sim": s i N
    EXPECT_EQ(phonesOf({{"s", 0}, {"i", 90}, {"N", 180}}, 240),
              (Phones{{"s", 90}, {synth::normalizePhoneSymbol("ĩ"), 150}}));
    // "mundo": m u~ N d U
    EXPECT_EQ(phonesOf({{"m", 0}, {"u~", 60}, {"N", 160}, {"d", 200}, {"U", 250}}, 300),
              (Phones{{"m", 60}, {synth::normalizePhoneSymbol("ũ"), 140}, {"d", 50}, {"ʊ", 50}}));
}

TEST(EspeakPhonemes, SchwaAndHiatusGiveTheirTimeToNeighbours) {
    // "partido": p a * @- tS i d U — the @- after the tap is not an articulation
    EXPECT_EQ(phonesOf({{"p", 0}, {"a", 50}, {"*", 150}, {"@-", 180}, {"tS", 200}}, 260),
              (Phones{{"p", 50}, {"a", 100}, {"ɾ", 40}, {"tʃ", 70}}));
    EXPECT_EQ(phonesOf({{"i", 0}, {";", 100}, {"a", 145}}, 245),
              (Phones{{"i", 122.5}, {"a", 122.5}}));
}

TEST(EspeakPhonemes, ShortInnerPausesMergeLongOnesAreRest) {
    EXPECT_EQ(phonesOf({{"a", 0}, {"_", 100}, {"a", 140}}, 240), (Phones{{"a", 120}, {"a", 120}}));
    EXPECT_EQ(phonesOf({{"a", 0}, {"_:", 100}, {"_", 250}, {"a", 400}}, 500),
              (Phones{{"a", 100}, {"#", 300}, {"a", 100}}));
    // leading silence before the first event, and a final 0 ms pause dropped
    EXPECT_EQ(phonesOf({{"p", 20}, {"a", 80}, {"_", 200}}, 200),
              (Phones{{"#", 20}, {"p", 60}, {"a", 120}}));
}

TEST(EspeakPhonemes, MapsEveryMnemonicOfTheSpec) {
    const std::vector<std::pair<std::string, std::vector<std::string>>> kSpec = {
        {"a", {"a"}},       {"e", {"e"}},       {"E", {"ɛ"}},       {"i", {"i"}},
        {"o", {"o"}},       {"O", {"ɔ"}},       {"u", {"u"}},       {"U", {"ʊ"}},
        {"y", {"ɪ"}},       {"&", {"ɐ"}},       {"&~", {"ɐ̃"}},      {"u~", {"ũ"}},
        {"o~", {"õ"}},      {"aI", {"a", "ɪ"}}, {"aU", {"a", "ʊ"}}, {"eI", {"e", "ɪ"}},
        {"eU", {"e", "ʊ"}}, {"EU", {"ɛ", "ʊ"}}, {"iU", {"i", "ʊ"}}, {"oI", {"o", "ɪ"}},
        {"OI", {"ɔ", "ɪ"}}, {"j", {"j"}},       {"w", {"w"}},       {"p", {"p"}},
        {"b", {"b"}},       {"t", {"t"}},       {"d", {"d"}},       {"k", {"k"}},
        {"g", {"g"}},       {"tS", {"tʃ"}},     {"dZ", {"dʒ"}},     {"f", {"f"}},
        {"v", {"v"}},       {"s", {"s"}},       {"z", {"z"}},       {"S", {"ʃ"}},
        {"Z", {"ʒ"}},       {"x", {"x"}},       {"s#", {"s"}},      {"m", {"m"}},
        {"n", {"n"}},       {"n^", {"ɲ"}},      {"l", {"l"}},       {"*", {"ɾ"}},
        {"R", {"r"}},       {"r", {"r"}},       {"l^", {"ʎ"}}};
    for (auto [mnemonic, phones] : kSpec) {
        std::vector<std::string> warnings;
        const auto got = phonesOf({{"p", 0}, {mnemonic, 100}, {"p", 200}}, 300, &warnings);
        std::vector<std::string> symbols;
        for (size_t i = 1; i + 1 < got.size(); ++i) {
            symbols.push_back(got[i].first);
        }
        for (auto& p : phones) {
            p = synth::normalizePhoneSymbol(p);
        }
        EXPECT_EQ(symbols, phones) << mnemonic;
        EXPECT_TRUE(warnings.empty()) << mnemonic;
    }
}

TEST(EspeakPhonemes, UnknownMnemonicWarnsAndFallsBack) {
    std::vector<std::string> warnings;
    EXPECT_EQ(phonesOf({{"p", 0}, {"a#", 50}}, 150, &warnings), (Phones{{"p", 50}, {"a", 100}}));
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("'a#' is not in the table; using 'a'"), std::string::npos);
    warnings.clear();
    EXPECT_EQ(phonesOf({{"a", 0}, {"Q", 100}, {"_", 300}}, 400, &warnings),
              (Phones{{"a", 100}, {"#", 300}}));
    EXPECT_EQ(warnings.size(), 1u);
}

}  // namespace
}  // namespace rosto::espeak
