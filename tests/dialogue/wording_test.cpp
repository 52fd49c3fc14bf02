// The attendant's own words: the shipped file, and what a wrong one is told.

#include "rosto/dialogue/wording.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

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
    "button_lip_reading_on Leitura labial: ligada\n"
    "key_correct Corrigir\n"
    "key_cancel Cancelar\n"
    "key_confirm Confirmar\n"
    "back_to_start Voltar ao início\n"
    "handoff_status Um atendente foi chamado. Aguarde aqui.\n"
    "expect_digits {n} números\n"
    "expect_range Um número de {min} a {max}\n"
    "expect_number Um número\n"
    "expect_cpf Os 11 números do CPF\n"
    "expect_date Dia, mês e ano: 8 números\n"
    "expect_day Um dia do mês, de 1 a 31\n"
    "expect_code {n} letras ou números\n"
    "spoken_on Navegação por voz ligada.\n"
    "spoken_off Navegação por voz desligada.\n"
    "spoken_option Para {opcao}, tecle {tecla}.\n"
    "spoken_numbers Tecle {teclas}.\n"
    "or ou\n"
    "spoken_entry {esperado}. Tecle Confirmar.\n"
    "spoken_welcome Tecle um número.\n"
    "spoken_handoff Tecle zero.\n"
    "spoken_help Os números escolhem.\n"
    "curtain_on Tela apagada.\n"
    "curtain_off Tela acesa.\n"
    "call_wait Um momento.\n"
    "call_failed Desculpe.\n"
    "list_more e mais {n}\n"
    "keep_typing Continue digitando quando quiser. Depois, tecle Confirmar.\n"
    "handoff_waiting Ainda estou chamando um atendente.\n"
    "spoken_offer Para navegação por voz, tecle zero.\n"
    "spoken_lit Tela acesa.\n"
    "spoken_choose Escolha uma opção pelo teclado.\n"
    "back Voltar\n"
    "call_no_cancel Esta etapa não pode ser cancelada.\n"
    "list_empty nenhum\n"
    "expect_money Um valor de {min} a {max}\n"
    "expect_money_any Um valor em reais\n";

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
    EXPECT_EQ(Wording::filledIn(w.expectRange, {{"min", "1"}, {"max", "9"}}), "Um número de 1 a 9");
}

TEST(Wording, AMissingEmptyUnknownOrRepeatedTextNamesTheFileAndLine) {
    EXPECT_THAT(errorOf(replaced(kComplete, "goodbye Até logo!\n", "")),
                HasSubstr("no 'goodbye' line"));
    EXPECT_THAT(errorOf(replaced(kComplete, "yes Sim", "yes")),
                HasSubstr("wording.conf:5: yes: no text"));
    EXPECT_THAT(errorOf(replaced(kComplete, "day dia", "dya dia")),
                HasSubstr("wording.conf:11: unknown key 'dya'"));
    const auto lastLine = std::count(kComplete.begin(), kComplete.end(), '\n');
    EXPECT_THAT(errorOf(kComplete + "no Nao\n"),
                HasSubstr("wording.conf:" + std::to_string(lastLine + 1) + ": no: given twice"));
    EXPECT_THAT(errorOf(replaced(kComplete, "{valor}", "o valor")),
                HasSubstr("wording.conf:7: read_back: expected {valor} once"));
    EXPECT_THAT(errorOf(replaced(kComplete, "{valor}", "{valor} {valor}")),
                HasSubstr("expected {valor} once"));
    EXPECT_THAT(errorOf(replaced(kComplete, "Sim", "S\xff")), HasSubstr("not UTF-8"));
}

// An operator's copy from before a text existed still starts the kiosk: the shipped text, and
// a warning that names the file and the key.
TEST(Wording, AnOperatorsOlderCopyTakesTheShippedTextForAMissingKey) {
    const Wording shipped = parseWording(kComplete, "shipped.conf");
    std::vector<std::string> warnings;
    const Wording w =
        parseWording(replaced(kComplete, "key_confirm Confirmar\n", ""), "/etc/rosto/wording.conf",
                     &shipped, [&](const std::string& m) { warnings.push_back(m); });
    EXPECT_EQ(w.keyConfirm, "Confirmar");
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_THAT(warnings[0], HasSubstr("/etc/rosto/wording.conf: no 'key_confirm' line"));
    EXPECT_THAT(errorOf(replaced(kComplete, "key_confirm Confirmar\n", "")),
                HasSubstr("no 'key_confirm' line"))
        << "without a shipped copy it is an error";
}

}  // namespace
}  // namespace rosto::dialogue
