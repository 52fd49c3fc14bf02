#include "rosto/dialogue/format.hpp"

#include <gtest/gtest.h>

namespace rosto::dialogue {
namespace {

TEST(Format, MoneyIsWrittenAsTheNormaliserReadsIt) {
    EXPECT_EQ(formatValue(Format::Money, "1234.56"), "R$ 1.234,56");
    EXPECT_EQ(formatValue(Format::Money, "1234.5"), "R$ 1.234,50");
    EXPECT_EQ(formatValue(Format::Money, "500"), "R$ 500,00");
    EXPECT_EQ(formatValue(Format::Money, "0.07"), "R$ 0,07");
    EXPECT_EQ(formatValue(Format::Money, "1000000"), "R$ 1.000.000,00");
    for (const char* bad : {"abc", "1.2.3", "12.34.567", "1,2,3", "", "1e5"}) {
        EXPECT_FALSE(formatValue(Format::Money, bad)) << bad;
    }
}

// A data file or a host written as a Brazilian author writes: decimal comma, points in threes.
TEST(Format, MoneyTimeAndDateAsABrazilianWritesThem) {
    EXPECT_EQ(formatValue(Format::Money, "6,45"), "R$ 6,45");
    EXPECT_EQ(formatValue(Format::Money, "1.234,56"), "R$ 1.234,56");
    EXPECT_EQ(formatValue(Format::Money, "1.234"), "R$ 1.234,00");
    EXPECT_EQ(formatValue(Format::Money, "12,5"), "R$ 12,50");
    EXPECT_FALSE(formatValue(Format::Money, "1.23,45"));
    EXPECT_EQ(formatValue(Format::Time, "8h"), "8h");
    EXPECT_EQ(formatValue(Format::Time, "22h45"), "22h45");
    EXPECT_EQ(formatValue(Format::Time, "22:45"), "22h45");
    EXPECT_EQ(formatValue(Format::Time, "8:05"), "8h05");
    EXPECT_FALSE(formatValue(Format::Time, "25h"));
    EXPECT_FALSE(formatValue(Format::Time, "8h5"));
    EXPECT_EQ(formatValue(Format::Date, "20/12/2026"), "20/12/2026");
    EXPECT_EQ(formatValue(Format::DayMonth, "20/12/2026"), "20/12");
    EXPECT_EQ(formatValue(Format::DayMonth, "2026-12-01"), "01/12");
    EXPECT_FALSE(formatValue(Format::Date, "31/02/2026"));
    EXPECT_STREQ(acceptedForms(Format::Money), "1234.56, 1.234,56, 6,45 or 500");
}

TEST(Format, ACountAgreesWithItsNumber) {
    EXPECT_EQ(countOf("1", "passagem/passagens"), "1 passagem");
    EXPECT_EQ(countOf("2", "passagem/passagens"), "2 passagens");
    EXPECT_EQ(countOf("0", "mala/malas"), "0 malas");
    EXPECT_FALSE(countOf("dois", "mala/malas"));
    EXPECT_FALSE(countOf("2", "malas"));
}

TEST(Format, DatesTimesDigitsOrdinals) {
    EXPECT_EQ(formatValue(Format::Date, "2026-12-13"), "13/12/2026");
    EXPECT_EQ(formatValue(Format::Date, "15"), "dia 15");
    EXPECT_FALSE(formatValue(Format::Date, "2026-02-30"));
    EXPECT_FALSE(formatValue(Format::Date, "2025-02-29"));
    EXPECT_EQ(formatValue(Format::Date, "2028-02-29"), "29/02/2028");
    EXPECT_EQ(formatValue(Format::Time, "14:30"), "14h30");
    EXPECT_EQ(formatValue(Format::Time, "09:00"), "9h");
    EXPECT_FALSE(formatValue(Format::Time, "24:00"));
    EXPECT_EQ(formatValue(Format::Digits, "123.456"), "1 2 3 4 5 6");
    EXPECT_EQ(formatValue(Format::Digits, "XK7"), "X K 7");
    EXPECT_FALSE(formatValue(Format::Digits, "ab"));
    EXPECT_EQ(formatValue(Format::Ordinal, "3"), "3º");
    EXPECT_FALSE(formatValue(Format::Ordinal, "0"));
}

TEST(Format, GreetingByTheHour) {
    EXPECT_EQ(greetingAt(4), "Boa noite");
    EXPECT_EQ(greetingAt(5), "Bom dia");
    EXPECT_EQ(greetingAt(11), "Bom dia");
    EXPECT_EQ(greetingAt(12), "Boa tarde");
    EXPECT_EQ(greetingAt(17), "Boa tarde");
    EXPECT_EQ(greetingAt(18), "Boa noite");
}

// Check digits worked by hand (mod 11) for the valid numbers; each invalid one changes one digit.
TEST(Cpf, CheckDigits) {
    for (const char* good : {"529.982.247-25", "52998224725", "111.444.777-35", "390.533.447-05"}) {
        EXPECT_TRUE(isValidCpf(good)) << good;
    }
    for (const char* bad : {"529.982.247-24", "529.982.247-15", "111.444.777-53", "111.111.111-11",
                            "00000000000", "5299822472", "529982247250", "529.982.247-2a", ""}) {
        EXPECT_FALSE(isValidCpf(bad)) << bad;
    }
}

}  // namespace
}  // namespace rosto::dialogue
