// One GLSL source for GL 3.3 and WebGL2: every lab's shaders, at every
// step and for every scene's choices, compile as GLSL 3.30 core and as GLSL
// ES 3.00 (glslang, as a driver of each would), the stubs and the
// solutions alike, and so do the function tests' probes.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "autograder/functions.h"
#include "autograder/glsl_calls.h"
#include "autograder/probe.h"
#include "framework/files.h"
#include "framework/lab.h"
#include "framework/renderer.h"
#include "framework/tests/test_util.h"

namespace texmap {
namespace {

namespace fs = std::filesystem;

std::vector<ShaderFile> read(const std::vector<std::string>& paths) {
    std::vector<ShaderFile> out;
    for (const std::string& p : paths) out.push_back({p, readTextFile(p)});
    return out;
}

std::vector<std::string> folders(const Lab& lab) {
    std::vector<std::string> out = {shaderDir(lab, false, "")};
    if (test::haveSolutions()) out.push_back(shaderDir(lab, true, ""));
    return out;
}

// Every set of defines a step program of the lab is compiled with.
std::set<std::string> everyDefines(const Lab& lab) {
    std::set<std::string> out;
    for (const auto& e : fs::directory_iterator(lab.folder() + "/scenes")) {
        if (e.path().extension() != ".toml") continue;
        Scene scene = loadScene(e.path().string());
        for (int step = 1; step <= lab.lastStep(); ++step) out.insert(sceneDefines(scene, lab, step));
    }
    return out;
}

TEST(Dialects, EveryLabsStepProgramsCompileAsGlsl330CoreAndAsGlslEs300) {
    for (const Lab& lab : allLabs())
        for (const std::string& dir : folders(lab)) {
            const ProgramFiles files = lab.programFiles(dir);
            const std::vector<ShaderFile> vertex = read(files.vertex), fragment = read(files.fragment);
            for (const std::string& defines : everyDefines(lab))
                for (GlslDialect d : {GlslDialect::Core330, GlslDialect::Es300}) {
                    const char* name = d == GlslDialect::Es300 ? "ES 3.00" : "3.30 core";
                    EXPECT_EQ(glslDialectErrors(d, false, defines, vertex), "") << dir << " vertex, " << name << "\n"
                                                                                << defines;
                    EXPECT_EQ(glslDialectErrors(d, true, defines, fragment), "") << dir << " fragment, " << name << "\n"
                                                                                 << defines;
                }
        }
}

TEST(Dialects, EveryFunctionTestsProbeCompilesAsGlslEs300) {
    for (const Lab& lab : allLabs())
        for (const std::string& dir : folders(lab))
            for (const FunctionSuite* suite : functionSuites(lab.id)) {
                std::vector<ShaderFile> fragment = lab.functionFiles(dir);
                if (!suite->adapter.empty()) fragment.push_back({"adapter", suite->adapter});
                fragment.push_back({"probe", probeSource(*suite)});
                EXPECT_EQ(glslDialectErrors(GlslDialect::Es300, true, "", fragment), "") << dir << " " << suite->name();
            }
}

// The check fails where ES differs: an int where a float is wanted is GLSL
// 3.30's implicit conversion, which ES 3.00 does not have.
TEST(Dialects, TheCheckSeesWhatOnlyOneDialectAccepts) {
    const std::vector<ShaderFile> implicit = {
        {"mine.glsl", "out vec4 outColor;\nvoid main() {\n    float x = 1;\n    outColor = vec4(x);\n}\n"}};
    EXPECT_EQ(glslDialectErrors(GlslDialect::Core330, true, "", implicit), "");
    std::string es = glslDialectErrors(GlslDialect::Es300, true, "", implicit);
    EXPECT_NE(es.find("mine.glsl:3"), std::string::npos) << es;
}

}  // namespace
}  // namespace texmap
