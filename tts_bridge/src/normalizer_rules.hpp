#pragma once

// The normaliser's rules: each pattern of written text (money, CPF, phone numbers, dates, times,
// percentages, ordinals, abbreviations, codes, plain numbers) and how to read it aloud.

#include <array>
#include <functional>
#include <optional>
#include <regex>
#include <string>
#include <string_view>
#include <vector>

#include "normalizer_words.hpp"

namespace rosto::tts_bridge {

// One pattern of written text and how to read it; tried only at a token's start whose first
// byte it can begin with, on a bounded window (no pattern needs more), so the cost does not grow
// with the input and no regex runs over unbounded text.
struct Rule {
    std::array<bool, 256> startsWith{};
    std::regex pattern;
    // The replacement, or nullopt to let later rules try (e.g. an impossible date).
    std::function<std::optional<std::string>(const Normalizer&, const Normalizer::Words&,
                                             const std::smatch&, std::string_view rest)>
        expand;
};

constexpr size_t kWindowBytes = 64;
// More digits than any pattern reads as a number (grouped billions have 12).
constexpr size_t kLongestNumberDigits = 32;

struct Normalizer::Rules {
    std::vector<Rule> all;
};

// In the order they are tried: the more specific first (a CPF before a plain number).
std::vector<Rule> makeRules(const Normalizer::Words& words);

}  // namespace rosto::tts_bridge
