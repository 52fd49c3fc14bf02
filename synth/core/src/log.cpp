#include "rosto/core/log.hpp"

#include <ostream>

namespace rosto::core {

WarningSink warningsTo(std::ostream& stream) {
    return [&stream](const std::string& message) {
        stream << "rosto: warning: " << message << '\n' << std::flush;
    };
}

}  // namespace rosto::core
