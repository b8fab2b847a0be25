#include "format.h"

#include <cstdarg>
#include <cstdio>

namespace texmap {

std::string format(const char* pattern, ...) {
    va_list args;
    va_start(args, pattern);
    va_list again;
    va_copy(again, args);
    int n = std::vsnprintf(nullptr, 0, pattern, args);
    va_end(args);
    std::string out(size_t(n > 0 ? n : 0) + 1, '\0');
    std::vsnprintf(out.data(), out.size(), pattern, again);
    va_end(again);
    out.pop_back();
    return out;
}

}  // namespace texmap
