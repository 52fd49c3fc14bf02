#pragma once

// Brazilian Portuguese text normalisation: what a kiosk writes ("R$ 1.234,56", "14h30",
// "13/12/2026", "LA3456") expanded into the words an attendant would say, with gender agreement.

#include <string>
#include <string_view>
#include <vector>

namespace rosto::tts {

enum class Gender { Masculine, Feminine };

// Cardinal number in words, 0 .. 999 999 999 999 ("mil duzentos e trinta e quatro").
std::string cardinal(long long n, Gender gender = Gender::Masculine);
// Ordinal in words, 1 .. 9999 ("vigésimo primeiro", "segunda").
std::string ordinal(int n, Gender gender = Gender::Masculine);

struct NormalizedText {
    std::string text;
    // Each piece of `text` and the span of the original it came from, in order, covering both.
    struct Piece {
        size_t textOffset, textLength;
        size_t originalOffset, originalLength;
    };
    std::vector<Piece> pieces;

    // The original span that the normalised range [offset, offset + length) came from.
    std::pair<size_t, size_t> originalSpan(size_t offset, size_t length) const;
};

NormalizedText normalize(std::string_view text);

}  // namespace rosto::tts
