// The cluster procedure of docs/visemes.md §3.3: which context each consonant sees.

#include <gtest/gtest.h>

#include "synth/helpers.hpp"

namespace rosto::synth {
namespace {

using test::rowsOf;

struct Expected {
    size_t index;         // position of the consonant in the phone list
    const char* context;  // left and right letters
    const char* viseme;
    const char* rule;
};

void expectRows(const std::string& phones, const std::vector<Expected>& expected) {
    const auto rows = rowsOf(phones);
    for (const auto& e : expected) {
        ASSERT_LT(e.index, rows.size()) << phones;
        EXPECT_EQ(rows[e.index].context, e.context) << phones << " @" << e.index;
        EXPECT_EQ(rows[e.index].viseme, e.viseme) << phones << " @" << e.index;
        EXPECT_EQ(rows[e.index].rule, e.rule) << phones << " @" << e.index;
    }
}

// The example table of §3.3, row by row.
TEST(ClusterProcedure, SpecExampleRows) {
    expectRows("# p a", {{1, "#A", "p1", "onset"}});
    expectRows("ʊ p a", {{1, "UA", "p1", "onset"}});
    expectRows("a ɾ t i", {{1, "AA", "ɾ1", "coda"}, {2, "AI", "t1", "onset"}});
    expectRows("ʊ t ɾ a", {{1, "UA", "t1", "onset-obstruent"}, {2, "AA", "ɾ1", "onset-liquid"}});
    expectRows("u ɾ ʃ ɐ", {{1, "UU", "ɾ2", "coda"}});
    expectRows("# p s i", {{1, "#I", "p1", "epenthesis"}, {2, "II", "s1", "onset"}});
}

// "trabalhista" after "partido": [t] sees [ʊ a] across the word boundary.
TEST(ClusterProcedure, AcrossWords) {
    expectRows("p a ɾ t i d ʊ t ɾ a b a ʎ i s t ɐ", {{7, "UA", "t1", "onset-obstruent"},
                                                     {8, "AA", "ɾ1", "onset-liquid"},
                                                     {10, "AA", "p1", "onset"},
                                                     {12, "AI", "ʎ1", "onset"},
                                                     {14, "II", "s1", "coda"},
                                                     {15, "IA", "t1", "onset"}});
}

TEST(Epenthesis, Pneu) {
    // [pi'new]: p takes a virtual [i], n sees it on the left
    expectRows("p n e w", {{0, "#I", "p1", "epenthesis"}, {1, "IA", "t1", "onset"}});
}

TEST(Epenthesis, Psicologia) {
    expectRows("p s i k o l o ʒ i a", {{0, "#I", "p1", "epenthesis"},
                                       {1, "II", "s1", "onset"},
                                       {3, "IU", "k3", "onset"},
                                       {5, "UU", "l4", "onset"},
                                       {7, "UI", "ʃ1", "onset"}});
}

TEST(Epenthesis, Advogado) {
    expectRows("a d v o g a d ʊ", {{1, "AI", "t1", "epenthesis"},
                                   {2, "IU", "f1", "onset"},
                                   {4, "UA", "k1", "onset"},
                                   {6, "AU", "t1", "onset"}});
}

TEST(Epenthesis, Ritmo) {
    // m is a possible coda, but before a vowel it is an onset
    expectRows("x i t m ʊ",
               {{0, "#I", "ɾ1", "onset"}, {2, "II", "t1", "epenthesis"}, {3, "IU", "p1", "onset"}});
}

TEST(Epenthesis, Pacto) {
    expectRows("p a k t ʊ", {{2, "AI", "k1", "epenthesis"}, {3, "IU", "t1", "onset"}});
}

TEST(Epenthesis, Abstrato) {
    // b needs [i]; s closes that virtual syllable; t ɾ is an onset
    expectRows("a b s t ɾ a t ʊ", {{1, "AI", "p1", "epenthesis"},
                                   {2, "II", "s1", "coda"},
                                   {3, "IA", "t1", "onset-obstruent"},
                                   {4, "AA", "ɾ1", "onset-liquid"},
                                   {6, "AU", "t1", "onset"}});
}

TEST(OnsetClusters, Prato) {
    expectRows("p ɾ a t ʊ", {{0, "#A", "p1", "onset-obstruent"},
                             {1, "AA", "ɾ1", "onset-liquid"},
                             {3, "AU", "t1", "onset"}});
}

TEST(OnsetClusters, Blusa) {
    expectRows("b l u z ɐ", {{0, "#U", "p2", "onset-obstruent"},
                             {1, "UU", "l4", "onset-liquid"},
                             {3, "UA", "s2", "onset"}});
}

TEST(OnsetClusters, Criado) {
    expectRows("k ɾ i a d ʊ", {{0, "#I", "k1", "onset-obstruent"},
                               {1, "II", "ɾ1", "onset-liquid"},
                               {4, "AU", "t1", "onset"}});
}

TEST(OnsetClusters, Flor) {
    expectRows("f l o ɾ", {{0, "#U", "f2", "onset-obstruent"},
                           {1, "UU", "l4", "onset-liquid"},
                           {3, "UU", "ɾ2", "coda"}});
}

TEST(Codas, Partido) {
    expectRows("p a ɾ t i d ʊ", {{0, "#A", "p1", "onset"},
                                 {2, "AA", "ɾ1", "coda"},
                                 {3, "AI", "t1", "onset"},
                                 {5, "IU", "t1", "onset"}});
}

TEST(Codas, Vargas) {
    expectRows("v a ɾ g a s", {{0, "#A", "f1", "onset"},
                               {2, "AA", "ɾ1", "coda"},
                               {3, "AA", "k2", "onset"},
                               {5, "AA", "s1", "coda"}});
}

TEST(Codas, Festa) {
    // e counts as [ɐ]: s closes "fes", t sees (e, a) = (A, A)
    expectRows("f ɛ s t ɐ", {{2, "AA", "s1", "coda"}, {3, "AA", "t2", "onset"}});
    expectRows("f e s t ɐ", {{2, "AA", "s1", "coda"}, {3, "AA", "t2", "onset"}});
}

TEST(Codas, MarAndMal) {
    expectRows("m a ɾ", {{0, "#A", "p1", "onset"}, {2, "AA", "ɾ1", "coda"}});
    expectRows("m a l", {{2, "AA", "l2", "coda"}});
    expectRows("m a ɾ #", {{2, "AA", "ɾ1", "coda"}});
}

TEST(Codas, TwoCodasInARow) {
    // "perspectiva": ɾ and s both close the syllable of e
    expectRows("p e ɾ s p e k tʃ i v ɐ", {{2, "AA", "ɾ1", "coda"},
                                          {3, "AA", "s1", "coda"},
                                          {4, "AA", "p1", "onset"},
                                          {6, "AI", "k1", "epenthesis"},
                                          {7, "II", "ʃ1", "onset"}});
}

TEST(Codas, NasalCoda) {
    // a transcriber's explicit coda nasal: "campo" k ɐ̃ m p ʊ
    expectRows("k ɐ̃ m p ʊ", {{2, "AA", "p1", "coda"}, {3, "AU", "p1", "onset"}});
}

TEST(Pauses, FinalConsonantThatCannotBeACodaTakesVirtualI) {
    // "internet": final t
    expectRows("i n t e ɾ n e t", {{1, "II", "t1", "coda"}, {7, "AI", "t1", "epenthesis"}});
    expectRows("a p # a", {{1, "AI", "p1", "epenthesis"}});
}

TEST(Pauses, WouldBeCodaAfterPauseTakesVirtualI) {
    // "stress" said without the prothetic vowel: s has no vowel to close
    expectRows("# s t ɾ ɛ s", {{1, "#I", "s1", "epenthesis"},
                               {2, "IA", "t1", "onset-obstruent"},
                               {3, "AA", "ɾ1", "onset-liquid"},
                               {5, "AA", "s1", "coda"}});
}

TEST(Pauses, LoneConsonantBetweenPauses) {
    expectRows("# p #", {{1, "#A", "p1", "lone"}});
    expectRows("ʃ", {{0, "#A", "ʃ1", "lone"}});
    expectRows("a # s # a", {{2, "#A", "s1", "lone"}});
}

TEST(Pauses, ConsonantAfterPauseSeesHash) {
    expectRows("a # t a", {{2, "#A", "t2", "onset"}});
    expectRows("u # k u", {{2, "#U", "k3", "onset"}});
}

TEST(Glides, CountAsVowelsForContext) {
    // "foi": j is a vowel; "mundial" m ũ d ʒ j a w: dʒ sees (U, I)
    expectRows("f o j", {{0, "#U", "f2", "onset"}});
    expectRows("m ũ dʒ j a w", {{2, "UI", "ʃ1", "onset"}});
}

TEST(Clusters, NasalPlusLiquidIsNotAnOnset) {
    // "enlatado": n closes "en"; only obstruents form onsets with a liquid
    expectRows("e n l a t a d ʊ", {{1, "AA", "t2", "coda"}, {2, "AA", "l2", "onset"}});
    // "abra" as eSpeak writes it (b R, printed as r): r is a liquid too
    expectRows("a b r a", {{1, "AA", "p1", "onset-obstruent"}, {2, "AA", "ɾ1", "onset-liquid"}});
}

TEST(Clusters, OnsetAfterCodaKeepsTheCodasVowelOnTheLeft) {
    // "Carlos": ɾ closes "car", l is the onset of "los" and sees (a, ʊ)
    expectRows("k a ɾ l ʊ s",
               {{2, "AA", "ɾ1", "coda"}, {3, "AU", "l1", "onset"}, {5, "UU", "s2", "coda"}});
    // "ampla": coda nasal then an onset cluster
    expectRows("a m p l ɐ", {{1, "AA", "p1", "coda"},
                             {2, "AA", "p1", "onset-obstruent"},
                             {3, "AA", "l2", "onset-liquid"}});
}

}  // namespace
}  // namespace rosto::synth
