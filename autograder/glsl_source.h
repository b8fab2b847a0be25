// glsl_source.h: reading a student's GLSL as the grader needs to: comments
// removed, object-like and function-like #defines expanded, and each
// function's body and the names it calls. Enough to recognise a stub left
// as shipped and to follow calls to a forbidden built-in through helpers and
// macros; not a GLSL compiler (the driver is that).
#pragma once
#include <map>
#include <set>
#include <string>
#include <vector>

namespace texmap {

struct GlslFunction {
    std::string name, body;       // body: between the braces, comments gone, whitespace collapsed
    int line = 0;                 // of the definition, in its file
    std::set<std::string> calls;  // every identifier followed by '(' in the body
};

struct GlslSource {
    std::map<std::string, GlslFunction> functions;  // by name (the last definition wins)
};

// `text` with comments replaced by spaces (line numbers kept).
std::string stripComments(const std::string& text);
// Comments removed and #defines expanded, then the functions found.
GlslSource readGlsl(const std::string& text);

}  // namespace texmap
