#pragma once

// The one UTF-8 decoder and encoder of the product (parsers, the phone-symbol normaliser, the
// text sent to speech).

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace rosto::core::utf8 {

// Decodes one sequence at byte `i`: returns the code point and advances `i` past it, or returns
// -1 (and leaves `i`) when the bytes there are not valid UTF-8 (overlong forms, surrogates and
// values beyond U+10FFFF are invalid).
int32_t decodeOne(std::string_view s, size_t& i);

// Appends `cp` encoded as UTF-8.
void append(std::string& out, uint32_t cp);

// Code points of valid UTF-8 `s` (the bytes that start a sequence), as an editor counts
// characters.
size_t countCodePoints(std::string_view s);

// The byte at which code point `n` (0-based) of `s` starts; s.size() when `s` has fewer.
size_t byteOfCodePoint(std::string_view s, size_t n);

// The start of the sequence that byte `i` belongs to: a cut at `i` never splits a character.
size_t startOfCodePoint(std::string_view s, size_t i);

// Every code point of `s`; an invalid byte is skipped (callers validate first).
std::vector<int32_t> decodeAll(std::string_view s);

}  // namespace rosto::core::utf8
