#include "framework/program.h"

#include <cctype>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <glm/gtc/type_ptr.hpp>
#include <sstream>
#include <utility>

#include "framework/files.h"

namespace texmap {

static bool warnings = true;
void Program::setWarnings(bool on) {
    warnings = on;
}

bool Program::warningsOn() {
    return warnings;
}

// Large enough for any shader a student writes; small enough that
// kLinesPerFile times the number of files stays far inside an int.
constexpr size_t kLinesPerFile = 100000;

namespace {

// Digits at line[i...], moved past; false when none (or too many for a line number).
bool readNumber(const std::string& line, size_t& i, std::string& digits) {
    size_t j = i;
    while (j < line.size() && j - i < 12 && std::isdigit(static_cast<unsigned char>(line[j]))) ++j;
    if (j == i || (j < line.size() && std::isdigit(static_cast<unsigned char>(line[j])))) return false;
    digits = line.substr(i, j - i), i = j;
    return true;
}

bool readText(const std::string& line, size_t& i, const char* text) {
    size_t n = std::strlen(text);
    if (line.compare(i, n, text) != 0) return false;
    i += n;
    return true;
}

}  // namespace

// Read by hand, not by regex: a log line may quote a student's line of any
// length (#error), and a backtracking regex over it can overflow the stack.
std::string mapShaderLog(const std::string& log, const std::vector<std::string>& paths) {
    // Returns "path:line" from the reported source number and line.
    auto place = [&](const std::string& source, const std::string& line) {
        size_t n = std::stoul(source), l = std::stoul(line);
        if (l > kLinesPerFile) n = l / kLinesPerFile, l %= kLinesPerFile;
        std::string path = n >= 1 && n <= paths.size() ? paths[n - 1] : "<preamble>";
        return path + ":" + std::to_string(l);
    };
    std::istringstream in(log);
    std::string line, out;
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty()) continue;
        std::string a, b, c;
        size_t i = 0;
        if (readNumber(line, i, a) && readText(line, i, ":") && readNumber(line, i, b) && readText(line, i, "(") &&
            readNumber(line, i, c) && readText(line, i, "): ")) {
            out += place(a, b) + ":" + c + ": " + line.substr(i);  // Mesa: 0:12(5): error: ...
        } else if (i = 0; readNumber(line, i, a) && readText(line, i, "(") && readNumber(line, i, b) &&
                          readText(line, i, ")") && (readText(line, i, " : ") || readText(line, i, ": "))) {
            out += place(a, b) + ": " + line.substr(i);  // NVIDIA: 0(12) : error ...
        } else if (i = 0; (readText(line, i, "ERROR: ") || readText(line, i, "WARNING: ")) && readNumber(line, i, a) &&
                          readText(line, i, ":") && readNumber(line, i, b) && readText(line, i, ": ")) {
            out += place(a, b) + ": " + (line[0] == 'E' ? "error: " : "warning: ") + line.substr(i);
        } else {
            out += line;
        }
        out += "\n";
    }
    return out;
}

static std::string infoLog(GLuint object, bool isProgram) {
    GLint length = 0;
    isProgram ? glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length)
              : glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
    std::string log(size_t(std::max(length, 1)), '\0');
    isProgram ? glGetProgramInfoLog(object, length, nullptr, log.data())
              : glGetShaderInfoLog(object, length, nullptr, log.data());
    log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
    return log;
}

static GlslDialect dialect = GlslDialect::Core330;

std::string versionPreamble(GlslDialect d) {
    // ES has no default float precision in fragment shaders: every float and
    // int is highp, as GL 3.3's are.
    return d == GlslDialect::Core330 ? "#version 330 core\n"
                                     : "#version 300 es\nprecision highp float;\nprecision highp int;\n";
}

void setGlslDialect(GlslDialect d) {
    dialect = d;
}

GlslDialect glslDialect() {
    return dialect;
}

static GLuint compileStage(GLenum stage, const std::vector<ShaderFile>& files, const std::string& defines,
                           std::string& errors) {
    std::vector<std::string> parts{versionPreamble(dialect) + defines};
    std::vector<std::string> paths;
    for (size_t i = 0; i < files.size(); ++i) {
        // "#line L N": the next line is line L of source string N. Mesa logs
        // every message as source 0, so the file number also rides in the
        // line number: line L of file N is reported as N * kLinesPerFile + L.
        const size_t n = i + 1;
        // A byte-order mark (Windows editors write one) is no GLSL: dropped.
        const std::string& text = files[i].text;
        const size_t bom = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
        parts.push_back("#line " + std::to_string(n * kLinesPerFile + 1) + " " + std::to_string(n) + "\n" +
                        text.substr(bom) + "\n");
        paths.push_back(files[i].path);
    }
    std::vector<const char*> strings;
    for (const auto& p : parts) strings.push_back(p.c_str());
    GLuint shader = glCreateShader(stage);
    glShaderSource(shader, GLsizei(strings.size()), strings.data(), nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        std::string log = mapShaderLog(infoLog(shader, false), paths);
        errors += log.empty() ? "shader failed to compile, and the driver gave no reason\n" : log;
        glDeleteShader(shader);
        return 0;
    }
    return shader;
}

Program compileProgram(const std::vector<ShaderFile>& vertex, const std::vector<ShaderFile>& fragment,
                       const std::string& defines) {
    std::string errors;
    GLuint vs = compileStage(GL_VERTEX_SHADER, vertex, defines, errors);
    GLuint fs = compileStage(GL_FRAGMENT_SHADER, fragment, defines, errors);
    if (!vs || !fs) {
        if (vs) glDeleteShader(vs);
        if (fs) glDeleteShader(fs);
        throw ShaderError(errors);
    }
    Program program;
    program.id_ = glCreateProgram();
    glAttachShader(program.id_, vs);
    glAttachShader(program.id_, fs);
    // The meshes' attribute numbers, fixed so every lab's VAO fits every program.
    glBindAttribLocation(program.id_, 0, "position");
    glBindAttribLocation(program.id_, 1, "normal");
    glBindAttribLocation(program.id_, 2, "texCoords");
    glLinkProgram(program.id_);
    // Shaders can go once linked; the program keeps what it needs.
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(program.id_, GL_LINK_STATUS, &ok);
    if (!ok) {
        std::string names;
        for (const auto& f : fragment) names += (names.empty() ? "" : ", ") + f.path;
        throw ShaderError(names + ": link error: " + infoLog(program.id_, true));
    }
    TEXMAP_GL_CHECK();
    return program;
}

static std::vector<ShaderFile> readShaderFiles(const std::vector<std::string>& paths);

Program loadProgram(const ProgramFiles& files) {
    std::vector<ShaderFile> vertex = readShaderFiles(files.vertex);  // in order: the first missing file is named
    std::vector<ShaderFile> fragment = readShaderFiles(files.fragment);
    return compileProgram(vertex, fragment, files.defines);
}

Program::~Program() {
    if (id_) glDeleteProgram(id_);
}

Program::Program(Program&& o) noexcept {
    *this = std::move(o);
}

Program& Program::operator=(Program&& o) noexcept {
    if (this != &o) {
        if (id_) glDeleteProgram(id_);
        id_ = std::exchange(o.id_, 0);
        locations_ = std::move(o.locations_);
    }
    return *this;
}

GLint Program::uniform(const char* name, bool warn) {
    auto it = locations_.find(name);
    if (it == locations_.end()) it = locations_.emplace(name, Location{glGetUniformLocation(id_, name), false}).first;
    Location& l = it->second;
    if (l.location < 0 && warn && warnings && !l.warned) {
        std::fprintf(stderr,
                     "warning: uniform '%s' is not active in the program (misspelt, or "
                     "unused so the compiler removed it)\n",
                     name);
        l.warned = true;
    }
    return l.location;
}

void Program::set(const char* n, int v) {
    glUniform1i(uniform(n), v);
}
void Program::set(const char* n, float v) {
    glUniform1f(uniform(n), v);
}
void Program::set(const char* n, const glm::vec2& v) {
    glUniform2fv(uniform(n), 1, glm::value_ptr(v));
}
void Program::set(const char* n, const glm::vec3& v) {
    glUniform3fv(uniform(n), 1, glm::value_ptr(v));
}
void Program::set(const char* n, const glm::vec4& v) {
    glUniform4fv(uniform(n), 1, glm::value_ptr(v));
}
void Program::set(const char* n, const glm::ivec2& v) {
    glUniform2iv(uniform(n), 1, glm::value_ptr(v));
}
void Program::set(const char* n, const glm::mat3& m) {
    glUniformMatrix3fv(uniform(n), 1, GL_FALSE, glm::value_ptr(m));
}
void Program::set(const char* n, const glm::mat4& m) {
    glUniformMatrix4fv(uniform(n), 1, GL_FALSE, glm::value_ptr(m));
}

static std::vector<ShaderFile> readShaderFiles(const std::vector<std::string>& paths) {
    std::vector<ShaderFile> out;
    for (const auto& p : paths) out.push_back({p, readTextFile(p)});  // in order: the first missing file is named
    return out;
}

Program& ProgramCache::get(const std::string& defines) {
    auto it = programs_.find(defines);
    if (it != programs_.end()) return it->second;
    if (!read_) {
        vertex_ = readShaderFiles(files_.vertex);
        fragment_ = readShaderFiles(files_.fragment);
        read_ = true;
    }
    Program p = compileProgram(vertex_, fragment_, files_.defines + defines);
    return programs_.emplace(defines, std::move(p)).first->second;
}

bool ReloadingPrograms::poll() {
    std::vector<std::filesystem::file_time_type> now;
    for (const auto* list : {&files_.vertex, &files_.fragment})
        for (const auto& path : *list) {
            std::error_code ec;
            now.push_back(std::filesystem::last_write_time(path, ec));
        }
    if (polled_ && now == stamps_) return false;
    polled_ = true;
    stamps_ = now;
    generation_++;
    return true;
}

Program* ReloadingPrograms::program(const std::string& defines) {
    Variant& v = variants_[defines];
    if (v.generation != generation_) {
        v.generation = generation_;
        try {
            ProgramFiles files = files_;
            files.defines += defines;
            v.program = loadProgram(files);
            v.error.clear();
            builds_++;
        } catch (const Error& e) {
            v.error = e.what();  // the last good program stays
        }
    }
    error_ = v.error;
    return v.program ? &v.program : nullptr;
}

}  // namespace texmap
