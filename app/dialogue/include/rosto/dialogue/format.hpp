#pragma once

// Values as the attendant writes them, so that the pt-BR normaliser reads them naturally:
// "{saldo:money}" → "R$ 1.234,56", "{dia:date}" → "13/12/2026", "{hora:time}" → "14h30",
// "{codigo:digits}" → "1 2 3", "{n:ordinal}" → "3º".

#include <optional>
#include <string>
#include <string_view>

namespace rosto::dialogue {

// Count: "{n:count passagem/passagens}" → "1 passagem", "2 passagens" (the number of a slot or
// the items of a list); DayMonth: a date without its year, "12/12" (said "doze de dezembro");
// List: "{lancamentos:list}", a host's list said by the script's format.
enum class Format { Plain, Money, Date, DayMonth, Time, Digits, Ordinal, Count, List };

std::optional<Format> formatNamed(std::string_view name);
const char* formatName(Format format);

// `value` written in `format`, or nullopt when it does not fit (e.g. "abc" as money). Values are
// read as a data file or a host writes them, plainly or as a Brazilian author does: money
// "1234.56", "6,45", "1.234,56"; date "2026-12-13", "13/12/2026" (or a day of month "13"); time
// "14:30", "8h", "22h45"; digits and ordinals as digits; a count as a whole number.
std::optional<std::string> formatValue(Format format, const std::string& value);
// An amount of money as centavos ("4,40", "4.40", "1.234,56", "30" → 440, 440, 123456, 3000);
// nullopt when it is not money, has more than two places of cents, or is negative or above
// 100 billion reais.
std::optional<long long> centavosOf(const std::string& money);
// Centavos as the host is sent them: "30.00", "1234.56".
std::string decimalOf(long long centavos);
// The forms `format` accepts, for a message that refuses a value.
const char* acceptedForms(Format format);

// "1 passagem", "2 passagens", from a count and "singular/plural" (the pt-BR normaliser says the
// number in the noun's gender: "uma passagem"); nullopt for a count that is not a whole number.
std::optional<std::string> countOf(const std::string& count, const std::string& nouns);

// "Bom dia" (5-11 h), "Boa tarde" (12-17 h), "Boa noite" (18-4 h).
std::string greetingAt(int hour);

// The hour (0-23) on the terminal's own clock, in its time zone: what {saudacao} greets by.
int terminalHour();

// A CPF (11 digits, with or without . and -) whose two check digits are right (mod 11), and
// not one of the all-same-digit numbers that pass the check but are never issued.
bool isValidCpf(std::string_view text);

}  // namespace rosto::dialogue
