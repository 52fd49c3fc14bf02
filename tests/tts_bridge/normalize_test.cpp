// pt-BR normalisation, table-driven: what a Brazilian attendant would say.

#include "rosto/tts_bridge/normalize.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include "rosto/core/error.hpp"
#include "rosto/core/file_io.hpp"
#include "support/speech.hpp"

namespace rosto::tts_bridge {
namespace {

using ::testing::HasSubstr;

// The shipped word lists (config/speech/pt-br.normalizer).
NormalizedText normalize(std::string_view text) {
    return test::normalizer()->normalize(text);
}
std::string cardinal(long long n, Gender g = Gender::Masculine) {
    return test::normalizer()->cardinal(n, g);
}

struct Case {
    const char* written;
    const char* spoken;
};

class Normalization : public ::testing::TestWithParam<Case> {};

TEST_P(Normalization, ReadsAsAnAttendantWould) {
    EXPECT_EQ(normalize(GetParam().written).text, GetParam().spoken) << GetParam().written;
}

const Case kCases[] = {
    // cardinals
    {"0", "zero"},
    {"1", "um"},
    {"7", "sete"},
    {"10", "dez"},
    {"14", "quatorze"},
    {"16", "dezesseis"},
    {"19", "dezenove"},
    {"21", "vinte e um"},
    {"55", "cinquenta e cinco"},
    {"99", "noventa e nove"},
    {"100", "cem"},
    {"101", "cento e um"},
    {"110", "cento e dez"},
    {"200", "duzentos"},
    {"345", "trezentos e quarenta e cinco"},
    {"500", "quinhentos"},
    {"999", "novecentos e noventa e nove"},
    {"1000", "mil"},
    {"1001", "mil e um"},
    {"1050", "mil e cinquenta"},
    {"1100", "mil e cem"},
    {"1200", "mil e duzentos"},
    {"1.234", "mil duzentos e trinta e quatro"},
    {"2000", "dois mil"},
    {"2026", "dois mil e vinte e seis"},
    {"10.000", "dez mil"},
    {"21.000", "vinte e um mil"},
    {"100.000", "cem mil"},
    {"101.000", "cento e um mil"},
    {"999.999", "novecentos e noventa e nove mil novecentos e noventa e nove"},
    {"1.000.000", "um milhão"},
    {"1.200.000", "um milhão e duzentos mil"},
    {"1.000.234", "um milhão duzentos e trinta e quatro"},
    {"2.500.000", "dois milhões e quinhentos mil"},
    {"3.000.000.000", "três bilhões"},
    {"1.000.000.001", "um bilhão e um"},
    {"-5", "menos cinco"},
    // decimals with comma
    {"3,5", "três vírgula cinco"},
    {"2,25", "dois vírgula vinte e cinco"},
    {"0,05", "zero vírgula zero cinco"},
    // gender agreement with the noun that follows
    {"1 pessoa", "uma pessoa"},
    {"2 pessoas", "duas pessoas"},
    {"2 dias", "dois dias"},
    {"2 horas", "duas horas"},
    {"22 malas", "vinte e duas malas"},
    {"200 pessoas", "duzentas pessoas"},
    {"200 reais", "duzentos reais"},
    {"2.000 pessoas", "duas mil pessoas"},
    {"302 parcelas", "trezentas e duas parcelas"},
    {"3 opções", "três opções"},
    {"1 passagem", "uma passagem"},
    // a decimal is read as a number, not agreed with the noun after it
    {"2,5 horas", "dois vírgula cinco horas"},
    {"1,5 hora", "um vírgula cinco hora"},
    {"21,2 pessoas", "vinte e um vírgula dois pessoas"},
    // money
    {"R$ 1.234,56", "mil duzentos e trinta e quatro reais e cinquenta e seis centavos"},
    {"R$ 1,00", "um real"},
    {"R$ 2,00", "dois reais"},
    {"R$ 0,50", "cinquenta centavos"},
    {"R$ 0,01", "um centavo"},
    {"R$ 10", "dez reais"},
    {"R$ 5,3", "cinco reais e trinta centavos"},
    {"R$1.000.000,00", "um milhão de reais"},
    {"R$ 1.500.000,00", "um milhão e quinhentos mil reais"},
    {"R$ 201,01", "duzentos e um reais e um centavo"},
    // percentages
    {"15%", "quinze por cento"},
    {"100%", "cem por cento"},
    {"2,5 %", "dois vírgula cinco por cento"},
    // ordinals
    {"1º", "primeiro"},
    {"2ª", "segunda"},
    {"3º andar", "terceiro andar"},
    {"10ª", "décima"},
    {"21º", "vigésimo primeiro"},
    {"100º", "centésimo"},
    {"42ª", "quadragésima segunda"},
    // dates
    {"13/12/2026", "treze de dezembro de dois mil e vinte e seis"},
    {"01/01/2000", "primeiro de janeiro de dois mil"},
    {"7/9/1822", "sete de setembro de mil oitocentos e vinte e dois"},
    {"25/03", "vinte e cinco de março"},
    {"31/12/99", "trinta e um de dezembro de mil novecentos e noventa e nove"},
    {"13/12/26", "treze de dezembro de dois mil e vinte e seis"},
    // times
    {"14h30", "quatorze horas e trinta minutos"},
    {"14:30", "quatorze horas e trinta minutos"},
    {"9h", "nove horas"},
    {"1h", "uma hora"},
    {"2h15", "duas horas e quinze minutos"},
    {"21h01", "vinte e uma horas e um minuto"},
    {"0h05", "zero hora e cinco minutos"},
    // phone numbers and CPF, digit by digit in their groups
    {"(11) 98765-4321", "um um, nove oito sete seis cinco, quatro três dois um"},
    {"3456-7890", "três quatro cinco seis, sete oito nove zero"},
    {"123.456.789-09", "um dois três, quatro cinco seis, sete oito nove, zero nove"},
    // flight and booking codes, spelled
    {"LA3456", "ele á três quatro cinco seis"},
    {"voo G31234", "voo gê três um dois três quatro"},
    {"localizador XK7P2Q", "localizador xis cá sete pê dois quê"},
    // abbreviations
    {"Sr. Silva", "senhor Silva"},
    {"Sra. Souza", "senhora Souza"},
    {"Dr. Lima", "doutor Lima"},
    {"Dra. Costa", "doutora Costa"},
    {"nº 5", "número cinco"},
    {"Av. Paulista", "avenida Paulista"},
    // in sentences; words and punctuation untouched
    {"Seu voo sai às 14h30.", "Seu voo sai às quatorze horas e trinta minutos."},
    {"Total: R$ 12,90.", "Total: doze reais e noventa centavos."},
    {"Bom dia!", "Bom dia!"},
    {"Sala 3, guichê 12", "Sala três, guichê doze"},
    {"A consulta é no dia 5/6 às 8h.", "A consulta é no dia cinco de junho às oito horas."},
    // not a date, not a time: read as numbers
    {"32/13", "trinta e dois/treze"},
    {"12/13", "doze/treze"},      // month 13: a fraction-like pair, not a date
    {"00/12", "zero zero/doze"},  // day 0: not a date; "00" read as written
    {"25h", "25h"},
};

INSTANTIATE_TEST_SUITE_P(PtBr, Normalization, ::testing::ValuesIn(kCases));

TEST(NormalizationTable, HasAtLeastSixtyCases) {
    EXPECT_GE(std::size(kCases), 60u);
}

TEST(NormalizedText, MapsSpokenWordsBackToTheWrittenToken) {
    const NormalizedText n = normalize("Pague R$ 12,90 hoje");
    const std::string spoken = n.text;  // "Pague doze reais e noventa centavos hoje"
    const auto at = spoken.find("noventa");
    ASSERT_NE(at, std::string::npos);
    const auto [offset, length] = n.originalSpan(at, 7);
    EXPECT_EQ(std::string("Pague R$ 12,90 hoje").substr(offset, length), "R$ 12,90");
    const auto hoje = spoken.find("hoje");
    const auto [o2, l2] = n.originalSpan(hoje, 4);
    EXPECT_EQ(std::string("Pague R$ 12,90 hoje").substr(o2, l2), "hoje");
}

TEST(Cardinal, FeminineAndLimits) {
    EXPECT_EQ(cardinal(2, Gender::Feminine), "duas");
    EXPECT_EQ(cardinal(1, Gender::Feminine), "uma");
    EXPECT_EQ(cardinal(500, Gender::Feminine), "quinhentas");
    EXPECT_EQ(cardinal(100, Gender::Feminine), "cem");
    EXPECT_EQ(cardinal(2000000, Gender::Feminine), "dois milhões");  // milhão is masculine
    EXPECT_EQ(cardinal(999999999999LL),
              "novecentos e noventa e nove bilhões novecentos e noventa e nove milhões "
              "novecentos e noventa e nove mil novecentos e noventa e nove");
}

// The words are data: the shipped file with one word changed reads with that word.
TEST(NormalizerWords, AreReadFromTheWordsFile) {
    const std::string shipped =
        core::readFile(std::string(ROSTO_SOURCE_CONFIG_DIR) + "/speech/pt-br.normalizer");
    std::string edited = shipped;
    const auto at = edited.find("abbreviation     Dr     doutor");
    ASSERT_NE(at, std::string::npos);
    edited.replace(at, 30, "abbreviation     Dr     médico");
    edited += "abbreviation Prof professor\nfeminine fatura faturas\n";
    const Normalizer n = Normalizer::parse(edited, "edited.normalizer");
    EXPECT_EQ(n.normalize("Dr. Silva").text, "médico Silva");
    EXPECT_EQ(n.normalize("Prof. Lima").text, "professor Lima");
    EXPECT_EQ(n.normalize("2 faturas").text, "duas faturas");
    EXPECT_EQ(normalize("Dr. Silva").text, "doutor Silva");
}

std::string errorOf(const std::string& content) {
    try {
        Normalizer::parse(content, "w.normalizer");
    } catch (const core::InputError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(NormalizerWords, BadFilesNameTheFileLineAndProblem) {
    const std::string shipped =
        core::readFile(std::string(ROSTO_SOURCE_CONFIG_DIR) + "/speech/pt-br.normalizer");
    EXPECT_THAT(errorOf("units zero\n"), HasSubstr("w.normalizer:1: expected 'normalizer 1'"));
    EXPECT_THAT(errorOf("normalizer 1\nunits zero um\n"),
                HasSubstr("w.normalizer:2: units: expected 10 words ('-' for none), found 2"));
    EXPECT_THAT(errorOf("normalizer 1\nunist zero\n"),
                HasSubstr("w.normalizer:2: unknown key 'unist'; expected one of"));
    EXPECT_THAT(errorOf(shipped + "hundred cem\n"),
                HasSubstr("hundred: given twice (first at line"));
    EXPECT_THAT(errorOf(shipped + "abbreviation S.r senhor\n"),
                HasSubstr("abbreviation: 'S.r' must be letters"));
    EXPECT_THAT(errorOf("normalizer 1\nhundred cem\n"), HasSubstr("w.normalizer: missing: and,"));
}

// Amounts beyond billions are read digit by digit, never wrapped round or crashed on.
TEST(Normalization, HugeAmountsAreReadDigitByDigit) {
    EXPECT_EQ(normalize("R$ 9223372036854775808").text,
              "nove dois dois três três sete dois zero três seis oito cinco quatro sete sete cinco "
              "oito zero oito reais");
    EXPECT_EQ(normalize("R$ 999.999.999.999,99").text,
              "novecentos e noventa e nove bilhões novecentos e noventa e nove milhões novecentos "
              "e noventa e nove mil novecentos e noventa e nove reais e noventa e nove centavos");
    EXPECT_EQ(cardinal(std::numeric_limits<long long>::min()),
              "menos nove dois dois três três sete dois zero três seis oito cinco quatro sete "
              "sete cinco oito zero oito");
    EXPECT_EQ(normalize("-9223372036854775808").text,
              "menos nove dois dois três três sete dois zero três seis oito cinco quatro sete "
              "sete cinco oito zero oito");
}

// A run of digits longer than any number is read digit by digit, as a person reads a code.
TEST(Normalization, VeryLongDigitRunsAreSpelled) {
    const std::string digits(5000, '7');
    std::string spelled;
    for (int i = 0; i < 5000; ++i) {
        spelled += i == 0 ? "sete" : " sete";
    }
    EXPECT_EQ(normalize("conta " + digits + " fim").text, "conta " + spelled + " fim");
}

// One utterance has a longest text: beyond it the caller is told to split it, before any work.
TEST(Normalization, TextLongerThanAnUtteranceIsRefused) {
    EXPECT_NO_THROW(normalize(std::string(kMaxUtteranceTextBytes, 'a')));
    try {
        normalize(std::string(30000, '7'));
        FAIL() << "normalised";
    } catch (const core::InputError& e) {
        EXPECT_THAT(e.what(), ::testing::HasSubstr("30000 bytes, longer than one utterance may be "
                                                   "(20000 bytes); split it into sentences"));
    }
}

}  // namespace
}  // namespace rosto::tts_bridge
