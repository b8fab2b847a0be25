// program.h: GLSL programs built from several files per stage.
//
// Each stage is "#version 330 core", then each file preceded by "#line 1 N",
// so the driver numbers lines per file and every compiler message is mapped
// back to "labs/03-mirror/mirror.frag:17: error: ...". Files must not carry a
// #version line of their own.
//
// What this does not do: bind anything behind your back. use() is
// glUseProgram; the uniform setters need the program in use, as glUniform does.
#pragma once
#include <filesystem>
#include <glm/glm.hpp>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "framework/error.h"
#include "framework/gl.h"

namespace texmap {

struct ShaderFile {
    std::string path;  // shown in messages; read from disk by loadProgram
    std::string text;
};

struct ProgramFiles {
    std::vector<std::string> vertex, fragment;
    std::string defines;  // extra lines after #version, e.g. "#define STEP 2\n"
};

// Thrown for compile and link errors; what() is the mapped log.
class ShaderError : public Error {
  public:
    using Error::Error;
};

class Program {
  public:
    Program() = default;
    ~Program();
    Program(Program&& other) noexcept;
    Program& operator=(Program&& other) noexcept;
    Program(const Program&) = delete;
    Program& operator=(const Program&) = delete;

    GLuint id() const { return id_; }
    explicit operator bool() const { return id_ != 0; }
    void use() const { glUseProgram(id_); }

    // Location of a uniform, cached; -1 (and one warning) when the program
    // has no active uniform of that name: misspelt, or unused so the
    // compiler removed it.
    GLint uniform(const char* name, bool warn = true);
    // Sets a uniform only if the program has it, silently: for the common
    // uniforms every lab gets, which a given shader may not use.
    template <class T>
    void setIfActive(const char* name, const T& v) {
        if (uniform(name, false) >= 0) set(name, v);
    }
    void set(const char* name, int v);
    void set(const char* name, float v);
    void set(const char* name, const glm::vec2& v);
    void set(const char* name, const glm::vec3& v);
    void set(const char* name, const glm::vec4& v);
    void set(const char* name, const glm::ivec2& v);
    void set(const char* name, const glm::mat3& m);
    void set(const char* name, const glm::mat4& m);

    static void setWarnings(bool on);  // off in the grader, where stubs leave uniforms unused
    static bool warningsOn();

  private:
    friend Program compileProgram(const std::vector<ShaderFile>&, const std::vector<ShaderFile>&, const std::string&);
    GLuint id_ = 0;
    struct Location {
        GLint location;
        bool warned;
    };
    std::unordered_map<std::string, Location> locations_;  // every name looked up, found or not
};

// Compiles and links; throws ShaderError with every message mapped to its file and line.
// The GLSL every shader of ours is written in is the part GL 3.3 core and
// OpenGL ES 3.00 (WebGL2) share; the program puts the version line, and for
// ES the precision statements, in front. Native builds compile as 3.30 core.
enum class GlslDialect { Core330, Es300 };
std::string versionPreamble(GlslDialect dialect);
void setGlslDialect(GlslDialect dialect);  // for every program compiled after (the web build: Es300)
GlslDialect glslDialect();

Program compileProgram(const std::vector<ShaderFile>& vertex, const std::vector<ShaderFile>& fragment,
                       const std::string& defines = "");
// Reads the files (Error naming any that is missing) and compiles them.
Program loadProgram(const ProgramFiles& files);
// Rewrites a driver's info log: "0:17(5): error: x" (Mesa), "0(17) : error x"
// (NVIDIA) and "ERROR: 0:17: x" (others) become "file:17:5: error: x".
std::string mapShaderLog(const std::string& log, const std::vector<std::string>& paths);

// One set of files, compiled once per set of defines and kept: a lab's
// step and the choices a scene fixes are defines (lab.h), so each program
// holds only what it can reach, and a grading worker compiles each variant
// once however many scenes use it. The files are read once, at the first
// get(), so an edit in the middle of a grade changes nothing.
class ProgramCache {
  public:
    explicit ProgramCache(ProgramFiles files) : files_(std::move(files)) {}
    // Compiled at the first call for these defines (lines after the files'
    // own); throws Error for a missing file, ShaderError for the driver's no.
    Program& get(const std::string& defines);
    size_t size() const { return programs_.size(); }  // variants compiled so far

  private:
    ProgramFiles files_;
    bool read_ = false;
    std::vector<ShaderFile> vertex_, fragment_;
    std::map<std::string, Program> programs_;
};

// Hot reload: poll() notices a saved file, and each program is built again
// the next time it is asked for. A failed build keeps the last good program
// for those defines running and its message in error() until a build
// succeeds.
class ReloadingPrograms {
  public:
    explicit ReloadingPrograms(ProgramFiles files) : files_(std::move(files)) {}
    // True when a file changed since the last call (and on the first).
    bool poll();
    // Read the files again at the next build, whatever their times say (the
    // browser's file system keeps whole seconds).
    void invalidate() { generation_++; }
    // The program for these defines: built now if a file changed since it
    // was built, or it never was; null only when no build has succeeded.
    Program* program(const std::string& defines);
    // The message of the build program() last answered from; "" if it compiled.
    const std::string& error() const { return error_; }
    int builds() const { return builds_; }  // successful builds so far

  private:
    struct Variant {
        Program program;      // the last good one, or none
        int generation = -1;  // of the files it was last built from
        std::string error;
    };
    ProgramFiles files_;
    std::map<std::string, Variant> variants_;
    std::vector<std::filesystem::file_time_type> stamps_;
    int generation_ = 0, builds_ = 0;
    bool polled_ = false;
    std::string error_;
};

}  // namespace texmap
