#include "framework/gl.h"

#include <cstdio>
#include <string>

#include "framework/error.h"

namespace texmap {

#ifdef __EMSCRIPTEN__
// WebGL 2 says "OpenGL ES 3.0", and glad's GL loader would then load GL 3.0's
// calls only, leaving out samplers (3.3) that ES 3.0 has under the same
// names. It is shown 3.3 while it loads; what WebGL lacks comes back null.
static GetProcAddress webGetProc = nullptr;
static PFNGLGETSTRINGPROC webGetString = nullptr;
static const GLubyte* GLAPIENTRY versionForLoader(GLenum name) {
    return name == GL_VERSION ? reinterpret_cast<const GLubyte*>("3.3 (WebGL 2)") : webGetString(name);
}
static GLADapiproc loadForWeb(const char* name) {
    if (std::string(name) == "glGetString") {
        webGetString = reinterpret_cast<PFNGLGETSTRINGPROC>(webGetProc(name));
        return reinterpret_cast<GLADapiproc>(versionForLoader);
    }
    return webGetProc(name);
}
#endif

void loadGl(GetProcAddress getProc, const char* backend) {
#ifdef __EMSCRIPTEN__
    webGetProc = getProc;
    int version = gladLoadGL(loadForWeb);
    glad_glGetString = webGetString;
#else
    int version = gladLoadGL(getProc);
#endif
    if (version == 0) throw Error(std::string(backend) + ": could not load OpenGL entry points");
    int major = GLAD_VERSION_MAJOR(version), minor = GLAD_VERSION_MINOR(version);
    if (major * 10 + minor < 33)
        throw Error(std::string(backend) + ": OpenGL " + std::to_string(major) + "." + std::to_string(minor) +
                    " found, 3.3 core needed");
#ifndef NDEBUG
    installGlDebugOutput();
#endif
}

static bool webGl = kWebGl;

bool webGlRules() {
    return webGl;
}

void setWebGlRules(bool on) {
    webGl = kWebGl || on;
}

const char* glErrorName(GLenum error) {
    switch (error) {
        case GL_INVALID_ENUM:
            return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE:
            return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION:
            return "GL_INVALID_OPERATION";
        case GL_INVALID_FRAMEBUFFER_OPERATION:
            return "GL_INVALID_FRAMEBUFFER_OPERATION";
        case GL_OUT_OF_MEMORY:
            return "GL_OUT_OF_MEMORY";
        default:
            return "unknown GL error";
    }
}

int checkGlErrors(const char* file, int line) {
    int count = 0;
    // A lost context can report the same error forever; stop after a few.
    for (GLenum e; count < 16 && (e = glGetError()) != GL_NO_ERROR; ++count)
        std::fprintf(stderr, "%s:%d: %s (0x%04x)\n", file, line, glErrorName(e), e);
    return count;
}

static void GLAPIENTRY onGlMessage(GLenum, GLenum type, GLuint, GLenum severity, GLsizei, const GLchar* message,
                                   const void*) {
    // Notifications (buffer placement hints and the like) are noise for a student.
    if (severity == GL_DEBUG_SEVERITY_NOTIFICATION) return;
    std::fprintf(stderr, "GL %s: %s\n", type == GL_DEBUG_TYPE_ERROR ? "error" : "warning", message);
}

void installGlDebugOutput() {
    if (!GLAD_GL_KHR_debug || !glDebugMessageCallback) return;
    glEnable(GL_DEBUG_OUTPUT);
    // Synchronous, so a debugger's backtrace stops at the call that caused it.
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(onGlMessage, nullptr);
}

}  // namespace texmap
