#pragma once

#include <optional>
#include <string>

#include "rosto/dialogue/script.hpp"

namespace rosto::dialogue {

std::string onlyDigits(const std::string& s);
// "1", "sim", "s" → true; "2", "não", "nao", "n" → false; anything else nothing.
std::optional<bool> yesOrNo(const std::string& value);
// The value as kept in its slot, or nullopt when it does not fit the question.
std::optional<std::string> parseInput(const Ask& ask, const std::string& raw);

}  // namespace rosto::dialogue
