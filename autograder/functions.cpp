#include "functions.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "framebuffer.h"
#include "mesh.h"
#include "texture.h"

namespace texmap {

static std::vector<FunctionSuite>& suites() {
    static std::vector<FunctionSuite> all;
    return all;
}

bool registerFunctionSuite(FunctionSuite suite) {
    suites().push_back(std::move(suite));
    return true;
}

const FunctionSuite* findFunctionSuite(const std::string& lab, const std::string& name) {
    for (const auto& s : suites())
        if (s.lab == lab && s.name == name) return &s;
    return nullptr;
}

std::vector<const FunctionSuite*> functionSuites(const std::string& lab) {
    std::vector<const FunctionSuite*> out;
    for (const auto& s : suites())
        if (s.lab == lab) out.push_back(&s);
    return out;
}

Program compileProbe(const Lab& lab, const FunctionSuite& suite, const std::string& shaderDir) {
    ProgramFiles files;
    files.vertex = {projectRoot() + "/autograder/probes/probe.vert"};
    for (const auto& f : lab.libraryFiles) files.fragment.push_back(lab.folder() + "/" + f);
    for (const auto& f : lab.studentFiles) files.fragment.push_back(shaderDir + "/" + f);
    files.fragment.push_back(projectRoot() + "/autograder/probes/" + lab.id + "/" + suite.name + ".frag");
    return loadProgram(files);
}

// Cases as a float texture, one per texel, rows of `width`.
static Texture caseTexture(const std::vector<FunctionCase>& cases, int width, bool second) {
    int height = int((cases.size() + size_t(width) - 1) / size_t(width));
    OIIO::ImageBuf image(OIIO::ImageSpec(width, height, 4, OIIO::TypeDesc::FLOAT));
    for (size_t i = 0; i < cases.size(); ++i) {
        const glm::vec4& v = second ? cases[i].in1 : cases[i].in0;
        image.setpixel(int(i % size_t(width)), int(i / size_t(width)), &v[0]);
    }
    Sampler nearest;
    nearest.minFilter = nearest.magFilter = GL_NEAREST;
    // AsStored: case i sits at texel (i % width, i / width), as gl_FragCoord sees it.
    return createTexture(image, ImageRows::AsStored, nearest);
}

std::vector<glm::vec4> runProbe(const FunctionSuite& suite, Program& probe, const std::vector<FunctionCase>& cases) {
    const int width = 64, height = int((cases.size() + 63) / 64);
    probe.use();
    std::shared_ptr<void> keep = suite.bind ? suite.bind(probe) : nullptr;
    // Units 0..3 belong to the suite's own textures; the cases go on 6 and 7.
    glActiveTexture(GL_TEXTURE6);
    Texture in0 = caseTexture(cases, width, false);
    glActiveTexture(GL_TEXTURE7);
    Texture in1 = caseTexture(cases, width, true);
    glActiveTexture(GL_TEXTURE0);
    probe.setIfActive("cases0", 6);
    probe.setIfActive("cases1", 7);
    Framebuffer target(width, height, ColorFormat::RGBA32F, false);
    target.bind();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    static Mesh* square = nullptr;  // the worker draws many probes; one square serves them all
    if (!square) square = new Mesh(makeSquare());
    square->draw();
    OIIO::ImageBuf image = target.read();  // top row first: flip back to GL rows
    std::vector<glm::vec4> out(cases.size());
    for (size_t i = 0; i < cases.size(); ++i)
        image.getpixel(int(i % size_t(width)), height - 1 - int(i / size_t(width)), &out[i][0], 4);
    return out;
}

FunctionCheck checkOutputs(const FunctionSuite& suite, const std::vector<FunctionCase>& cases,
                           const std::vector<glm::vec4>& outputs, double tolerance) {
    FunctionCheck check;
    check.total = long(cases.size());
    for (size_t i = 0; i < cases.size(); ++i) {
        double worst = 0;
        bool finite = true;
        for (int c = 0; c < suite.components; ++c) {
            double got = outputs[i][c], want = cases[i].expected[c];
            if (!std::isfinite(got)) finite = false;
            worst = std::max(worst, std::fabs(got - want));
        }
        if (!finite) check.nonFinite++, worst = INFINITY;
        check.maxError = std::max(check.maxError, worst);
        if (!(worst <= tolerance + cases[i].tolerance)) {
            if (check.firstWrong < 0) check.firstWrong = long(i);
            check.wrong++;
        }
    }
    return check;
}

std::string format(const char* pattern, ...) {
    char buf[512];
    va_list args;
    va_start(args, pattern);
    std::vsnprintf(buf, sizeof buf, pattern, args);
    va_end(args);
    return buf;
}

std::string showNumbers(const glm::dvec4& v, int components) {
    std::string s = components > 1 ? "(" : "";
    for (int c = 0; c < components; ++c) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.6g", v[c]);
        s += (c ? ", " : "") + std::string(buf);
    }
    return s + (components > 1 ? ")" : "");
}

}  // namespace texmap
