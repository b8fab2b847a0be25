// glsl_calls.h: a GLSL program's call graph as the compiler reads it. The
// program is preprocessed and parsed by glslang, the Khronos reference front
// end, so #if branches, macros split over lines, token pasting and overloads
// resolve exactly as a driver resolves them; each function is known by its
// full signature, so two overloads of one name are two functions. What the
// lab's rules follow; nothing here compiles for or runs on the GPU.
#pragma once
#include <map>
#include <set>
#include <string>
#include <vector>

#include "framework/program.h"

namespace texmap {

struct GlslCallGraph {
    struct Function {
        std::string name;                             // "bounce", as written
        std::string where;                            // "labs/03-mirror/mirror.glsl:12"
        std::set<std::string> calls;                  // the signatures of the user functions it calls
        std::map<std::string, std::string> builtins;  // built-in it calls -> where it first does
    };
    std::map<std::string, Function> functions;  // by signature, "bounce(vf3;vf3;"
};

// Parses the fragment stage made of `preamble` ("#version 330 core" and the
// defines) and `files`, as compileProgram joins them. Throws Error with
// glslang's first messages, mapped to the files, when it does not parse.
GlslCallGraph readCallGraph(const std::string& preamble, const std::vector<ShaderFile>& files);

// Why one stage (`fragment`, else vertex) of `files` after `preamble` does
// not compile as GLSL `dialect`, checked by glslang as a driver of it would;
// "" where it compiles. For the shaders that must run in both GL 3.3 and
// WebGL2 (GLSL ES 3.00).
std::string glslDialectErrors(GlslDialect dialect, bool fragment, const std::string& defines,
                              const std::vector<ShaderFile>& files);

// Builds glslang's tables of built-ins now (a first parse costs some 40 ms,
// later ones a few): called before forking workers, each inherits them.
void prepareCallGraphs();

// Whether readCallGraph recognises `name` as a built-in (a plan may forbid
// only those: an unknown name could never be found, a rule that never fires).
bool isTrackedBuiltin(const std::string& name);

// Each way an overload of `from` reaches one of `forbidden`, shortest first
// per function: "bounce -> helper calls reflect() (mirror.glsl:14)". The
// functions named in `stopAt` are not followed (another task's function:
// a call it makes is that task's to answer for).
std::vector<std::string> forbiddenCalls(const GlslCallGraph& graph, const std::string& from,
                                        const std::set<std::string>& forbidden,
                                        const std::set<std::string>& stopAt = {});

}  // namespace texmap
