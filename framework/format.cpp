#include "framework/format.h"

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

// The length of the well-formed UTF-8 character at s[i] (RFC 3629: no
// overlong form, no surrogate, nothing past U+10FFFF), or 0.
static size_t utf8Length(const std::string& s, size_t i) {
    auto byte = [&](size_t k) { return k < s.size() ? static_cast<unsigned char>(s[k]) : 0u; };
    auto tail = [&](size_t k) { return (byte(k) & 0xC0) == 0x80; };
    unsigned c = byte(i);
    if (c < 0x80) return 1;
    if (c >= 0xC2 && c <= 0xDF) return tail(i + 1) ? 2 : 0;
    if (c >= 0xE0 && c <= 0xEF) {
        unsigned lo = c == 0xE0 ? 0xA0 : 0x80, hi = c == 0xED ? 0x9F : 0xBF;
        return byte(i + 1) >= lo && byte(i + 1) <= hi && tail(i + 2) ? 3 : 0;
    }
    if (c >= 0xF0 && c <= 0xF4) {
        unsigned lo = c == 0xF0 ? 0x90 : 0x80, hi = c == 0xF4 ? 0x8F : 0xBF;
        return byte(i + 1) >= lo && byte(i + 1) <= hi && tail(i + 2) && tail(i + 3) ? 4 : 0;
    }
    return 0;
}

std::string printable(const std::string& bytes, bool oneLine) {
    std::string out;
    out.reserve(bytes.size());
    for (size_t i = 0; i < bytes.size();) {
        unsigned char c = static_cast<unsigned char>(bytes[i]);
        size_t n = utf8Length(bytes, i);
        bool control = c < 0x20 || c == 0x7F;
        if (control && !oneLine && (c == '\n' || c == '\t')) control = false;
        if (n == 0 || control) {
            out += format("\\x%02X", c);
            ++i;
            continue;
        }
        out.append(bytes, i, n);
        i += n;
    }
    return out;
}

}  // namespace texmap
