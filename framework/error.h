// error.h: the one exception type. Its message is ready to print: it starts
// with "file:line:column:" (or "file:") so an editor can jump to the place.
#pragma once
#include <stdexcept>
#include <string>

namespace texmap {

class Error : public std::runtime_error {
  public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// "path:line:column: message", leaving out the parts that are unknown (0).
std::string where(const std::string& path, int line = 0, int column = 0);

}  // namespace texmap
