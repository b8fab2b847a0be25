// format.h: printf into a std::string, for messages built from numbers.
#pragma once
#include <string>

namespace texmap {

std::string format(const char* pattern, ...) __attribute__((format(printf, 1, 2)));

}  // namespace texmap
