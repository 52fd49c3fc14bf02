#pragma once

// Brazilian Portuguese text normalisation: what a kiosk writes ("R$ 1.234,56", "14h30",
// "13/12/2026", "LA3456") expanded into the words an attendant would say, with gender agreement.
// The words are data (config/speech/pt-br.normalizer); the patterns are compiled once, when the
// normaliser is made, and tried only where a token can start with what they need.

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace rosto::tts_bridge {

enum class Gender { Masculine, Feminine };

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

// The longest text spoken as one utterance: pages of a kiosk's prompts, and a bound on the
// normaliser's and the synthesiser's work for one call.
inline constexpr size_t kMaxUtteranceTextBytes = 20'000;

class Normalizer {
  public:
    // The word lists of `file`; InputError (file:line) on a malformed or incomplete file.
    static Normalizer load(const std::filesystem::path& file);
    static Normalizer parse(std::string_view content, const std::string& source);

    // InputError when `text` is longer than kMaxUtteranceTextBytes.
    NormalizedText normalize(std::string_view text) const;

    // Cardinal number in words, 0 .. 999 999 999 999 ("mil duzentos e trinta e quatro").
    std::string cardinal(long long n, Gender gender = Gender::Masculine) const;
    // Ordinal in words, 1 .. 9999 ("vigésimo primeiro", "segunda").
    std::string ordinal(int n, Gender gender = Gender::Masculine) const;
    // The gender a number agrees with before `noun` (lower case).
    Gender genderOf(const std::string& noun) const;

    struct Words;
    struct Rules;

  private:
    explicit Normalizer(std::shared_ptr<const Words> words);

    std::shared_ptr<const Words> words_;
    std::shared_ptr<const Rules> rules_;
};

}  // namespace rosto::tts_bridge
