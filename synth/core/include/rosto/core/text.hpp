#pragma once

// Small text helpers shared by the parsers: line splitting, UTF-8 checks, number parsing,
// formatting.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rosto::core::text {

struct Line {
    int number;             // 1-based
    std::string_view text;  // without the line terminator (LF, CRLF or CR)
};

// Splits on LF, CRLF or lone CR; a final line without terminator is kept.
std::vector<Line> splitLines(std::string_view content);

// The lines of a data file that carry a statement: trimmed, without blank lines and without
// whole-line comments starting with ';'.
std::vector<Line> statementLines(std::string_view content);

// Splits on ASCII blanks (space, tab, vertical tab, form feed).
std::vector<std::string_view> splitFields(std::string_view line);

std::string_view trim(std::string_view s);

// The "KEY VALUE" statements of a settings file (settings.conf, kiosk.conf); InputError naming
// `source` and the line for a statement of another shape.
struct Setting {
    int line;
    std::string key;
    std::string value;
};
std::vector<Setting> settingLines(std::string_view content, const std::string& source);

// The setting's value as a whole number from `low` to `high`; InputError "KEY: expected a whole
// number from LOW to HIGH, found 'VALUE'" otherwise.
int wholeNumberSetting(const Setting& setting, int low, int high, const std::string& source);
// The same for a decimal ("21.5"): "KEY: expected a number from LOW to HIGH, found 'VALUE'".
double decimalSetting(const Setting& setting, double low, double high, const std::string& source);

// Returns the byte offset of the first invalid UTF-8 sequence, or nullopt when valid.
std::optional<size_t> findInvalidUtf8(std::string_view s);

// Decodes a file's bytes into UTF-8: strips a UTF-8 BOM, converts UTF-16 LE/BE text that starts
// with a BOM (Praat writes TextGrids with IPA that way). Throws InputError naming `source` when
// the bytes are not valid text.
std::string decodeTextFile(std::string_view bytes, const std::string& source);

// Strict decimal: digits with an optional fractional part ("85", "85.5", "0.25").
// Rejects signs, exponents, commas, "inf", "nan" and empty strings.
std::optional<double> parseDecimal(std::string_view s);

// True for a non-empty run of ASCII digits 0-9 and nothing else.
bool isDigits(std::string_view s);

// A-Z turned to a-z; every other byte (UTF-8 included) unchanged.
std::string lowerAscii(std::string s);

// `s` as it may be echoed in a message: quoted, control characters, NUL and bytes that are not
// UTF-8 written as \xNN (a terminal never receives an escape sequence from input), and cut after
// about `maxChars` characters with "…".
std::string echoed(std::string_view s, size_t maxChars = 60);

// A message for a terminal or a log: as echoed() but line by line and without the quotes, line
// breaks and tabs kept, each line cut after `maxLineChars` characters.
std::string printable(std::string_view message, size_t maxLineChars = 400);

// A record for the journal: as echoed() without the quotes, and line breaks, tabs, bidi
// controls and zero-width characters escaped too, so that one call is one line whatever a
// message holds (no forged records, no escape sequences, no text turned round).
std::string oneLine(std::string_view message, size_t maxChars = 400);

// Bidi controls (U+202A-202E, U+2066-2069, U+200E, U+200F, U+061C) and zero-width characters
// (U+200B-200D, U+2060, U+FEFF): nothing a customer can see, and what can disguise text.
bool invisibleFormatting(int32_t codePoint);

// Text from another system as it may be shown and spoken: control characters (NUL included),
// invisible formatting and bytes that are not UTF-8 removed.
std::string cleanedForShow(std::string_view text);

// Formats milliseconds with at most three decimals and no trailing zeros ("85", "85.5").
std::string formatMs(double ms);

}  // namespace rosto::core::text
