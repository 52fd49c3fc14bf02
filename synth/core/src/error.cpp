#include "rosto/core/error.hpp"

#include "rosto/core/text.hpp"

namespace rosto::core {

namespace {
std::string formatLocation(const std::string& source, int line, const std::string& message) {
    std::string text = source;
    if (line > 0) {
        text.append(":").append(std::to_string(line));
    }
    if (!text.empty()) {
        text.append(": ");
    }
    // Escaped here, once for every message: a NUL would end what() early, a control character
    // would reach the terminal or the journal.
    return text::printable(text.append(message));
}
}  // namespace

InputError::InputError(std::string source, int line, const std::string& message)
    : std::runtime_error(formatLocation(source, line, message)),
      source_(std::move(source)),
      line_(line),
      detail_(message) {}

InputError::InputError(const std::string& message)
    : std::runtime_error(text::printable(message)), detail_(message) {}

}  // namespace rosto::core
