#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rosto/dialogue/format.hpp"

namespace rosto::dialogue {

// A {name} or {name:format} in a sentence.
struct Placeholder {
    size_t offset = 0;  // of the '{'
    size_t length = 0;  // through the '}'
    std::string name;
    Format format = Format::Plain;
    std::string formatText;  // as written, for messages
    std::string argument;    // after the format's name: count's "passagem/passagens"
};

struct PlaceholderScan {
    std::vector<Placeholder> found;
    std::optional<std::string> problem;  // an unclosed brace, an empty name, an unknown format
};

PlaceholderScan scanPlaceholders(const std::string& text);

// `name` with the accents of Portuguese taken off ("preço" → "preco"), for a suggestion.
std::string unaccented(const std::string& name);

// The built-in value: the greeting of the hour.
inline constexpr const char* kGreetingPlaceholder = "saudacao";

}  // namespace rosto::dialogue
