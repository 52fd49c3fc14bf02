#pragma once

#include <stdexcept>
#include <string>

namespace rosto::core {

// Bad input from a user-supplied file or argument. Carries where the problem is so the
// top-level handler can print "file:line: message" and exit with the input-error status.
class InputError : public std::runtime_error {
  public:
    InputError(std::string source, int line, const std::string& message);
    explicit InputError(const std::string& message);

    const std::string& source() const { return source_; }
    int line() const { return line_; }  // 0 when the problem is not tied to a line
    const std::string& detail() const { return detail_; }

  private:
    std::string source_;
    int line_ = 0;
    std::string detail_;
};

}  // namespace rosto::core
