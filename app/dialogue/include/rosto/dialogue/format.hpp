#pragma once

// Values as the attendant writes them, so that the pt-BR normaliser reads them naturally:
// "{saldo:money}" → "R$ 1.234,56", "{dia:date}" → "13/12/2026", "{hora:time}" → "14h30",
// "{codigo:digits}" → "1 2 3", "{n:ordinal}" → "3º".

#include <optional>
#include <string>
#include <string_view>

namespace rosto::dialogue {

enum class Format { Plain, Money, Date, Time, Digits, Ordinal };

std::optional<Format> formatNamed(std::string_view name);
const char* formatName(Format format);

// `value` written in `format`, or nullopt when it does not fit (e.g. "abc" as money). Values are
// stored plainly: money "1234.56", date "2026-12-13" (or a day of month "13"), time "14:30",
// digits and ordinals as digits.
std::optional<std::string> formatValue(Format format, const std::string& value);

// "Bom dia" (5-11 h), "Boa tarde" (12-17 h), "Boa noite" (18-4 h).
std::string greetingAt(int hour);

// The hour (0-23) on the terminal's own clock, in its time zone: what {saudacao} greets by.
int terminalHour();

// A CPF (11 digits, with or without . and -) whose two check digits are right (mod 11), and
// not one of the all-same-digit numbers that pass the check but are never issued.
bool isValidCpf(std::string_view text);

}  // namespace rosto::dialogue
