#include "rosto/core/error.hpp"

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
    return text.append(message);
}
}  // namespace

InputError::InputError(std::string source, int line, const std::string& message)
    : std::runtime_error(formatLocation(source, line, message)),
      source_(std::move(source)),
      line_(line),
      detail_(message) {}

InputError::InputError(const std::string& message)
    : std::runtime_error(message), detail_(message) {}

}  // namespace rosto::core
