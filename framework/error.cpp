#include "framework/error.h"

namespace texmap {

std::string where(const std::string& path, int line, int column) {
    std::string s = path;
    if (line > 0) s += ":" + std::to_string(line);
    if (line > 0 && column > 0) s += ":" + std::to_string(column);
    return s + ": ";
}

}  // namespace texmap
