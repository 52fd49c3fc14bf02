#pragma once

#include <string>
#include <string_view>

namespace rosto::synth {

// Normalises an IPA phone symbol for lookup: precomposed nasal vowels (ã, ẽ, ĩ, õ, ũ) are
// decomposed to base + U+0303, combining marks are put in canonical order, tie bars
// (U+0361, U+035C) and stress or length marks (ˈ ˌ ː ˑ) are removed.
std::string normalizePhoneSymbol(std::string_view symbol);

}  // namespace rosto::synth
