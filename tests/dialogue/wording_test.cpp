// The attendant's own words: the shipped file, and what a wrong one is told.

#include "rosto/dialogue/wording.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rosto/core/error.hpp"
#include "support/wording.hpp"

namespace rosto::dialogue {
namespace {

using ::testing::HasSubstr;

const std::string kComplete =
    "; comment\n"
    "invitation Toque na tela para começar\n"
    "more_time Precisa de mais tempo?\n"
    "goodbye Até logo!\n"
    "yes Sim\n"
    "no Não\n"
    "read_back Você digitou {valor}. Está correto?\n"
    "a_number um número\n"
    "ending_in com final\n"
    "undisclosed sigiloso\n"
    "day dia\n"
    "button_repeat Repetir\n"
    "button_volume_down Volume −\n"
    "button_volume_up Volume +\n"
    "button_lip_reading Leitura labial\n"
    "button_lip_reading_on Leitura labial: ligada\n";

std::string errorOf(const std::string& content) {
    try {
        parseWording(content, "wording.conf");
    } catch (const core::InputError& e) {
        return e.what();
    }
    return "";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
    s.replace(s.find(from), from.size(), to);
    return s;
}

TEST(Wording, TheShippedFileHasEveryTextInPortuguese) {
    const Wording& w = test::shippedWording();
    EXPECT_EQ(w.invitation, "Toque na tela para começar");
    EXPECT_EQ(w.moreTime, "Precisa de mais tempo?");
    EXPECT_EQ(w.no, "Não");
    EXPECT_EQ(w.volumeDown, "Volume −");
    EXPECT_EQ(w.lipReadingOn, "Leitura labial: ligada");
    EXPECT_EQ(w.readBackOf("1 2 3"), "Você digitou 1 2 3. Está correto?");
}

TEST(Wording, TextsRunToTheEndOfTheLine) {
    const Wording w = parseWording(kComplete, "wording.conf");
    EXPECT_EQ(w.goodbye, "Até logo!");
    EXPECT_EQ(w.aNumber, "um número");
    EXPECT_EQ(w.readBackOf("dia 12"), "Você digitou dia 12. Está correto?");
}

TEST(Wording, AMissingEmptyUnknownOrRepeatedTextNamesTheFileAndLine) {
    EXPECT_THAT(errorOf(replaced(kComplete, "goodbye Até logo!\n", "")),
                HasSubstr("no 'goodbye' line"));
    EXPECT_THAT(errorOf(replaced(kComplete, "yes Sim", "yes")),
                HasSubstr("wording.conf:5: yes: no text"));
    EXPECT_THAT(errorOf(replaced(kComplete, "day dia", "dya dia")),
                HasSubstr("wording.conf:11: unknown key 'dya'"));
    EXPECT_THAT(errorOf(kComplete + "no Nao\n"), HasSubstr("wording.conf:17: no: given twice"));
    EXPECT_THAT(errorOf(replaced(kComplete, "{valor}", "o valor")),
                HasSubstr("wording.conf:7: read_back: expected {valor} once"));
    EXPECT_THAT(errorOf(replaced(kComplete, "{valor}", "{valor} {valor}")),
                HasSubstr("expected {valor} once"));
    EXPECT_THAT(errorOf(replaced(kComplete, "Sim", "S\xff")), HasSubstr("not UTF-8"));
}

}  // namespace
}  // namespace rosto::dialogue
