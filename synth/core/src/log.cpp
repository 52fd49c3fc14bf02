#include "rosto/core/log.hpp"

#include <ostream>

#include "rosto/core/text.hpp"

namespace rosto::core {

WarningSink warningsTo(std::ostream& stream) {
    return [&stream](const std::string& message) {
        // one record a line, whatever the message holds (a host's text, a file's name)
        stream << "rosto: warning: " << text::oneLine(message, 1000) << '\n' << std::flush;
    };
}

}  // namespace rosto::core
