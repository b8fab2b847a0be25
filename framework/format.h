// format.h: printf into a std::string, for messages built from numbers, and
// text from outside (file names, a student's source, a driver's log) made
// safe to print and to put in JSON.
#pragma once
#include <string>

namespace texmap {

std::string format(const char* pattern, ...) __attribute__((format(printf, 1, 2)));

// `bytes` as valid UTF-8 with nothing a terminal acts on: each byte that is
// not part of a well-formed UTF-8 character, and each control character
// (ESC, CR, ...) but newline and tab, written as \xHH; with `oneLine`,
// newline and tab too (a file name). Valid text is returned as it is.
std::string printable(const std::string& bytes, bool oneLine = false);

}  // namespace texmap
