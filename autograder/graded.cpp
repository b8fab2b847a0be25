#include "autograder/graded.h"

#include <filesystem>

#include "framework/image.h"
#include "framework/renderer.h"

namespace texmap {

namespace fs = std::filesystem;

// Golden images are named by the scene, and by the step only when the plan
// names one (a scene graded at several steps).
std::string goldenFile(const TestSpec& t) {
    return t.name + (t.step ? "@" + std::to_string(t.step) : "") + ".png";
}

std::string goldenPath(const std::string& lab, const TestSpec& t) {
    return projectRoot() + "/autograder/golden/" + lab + "/" + goldenFile(t);
}

std::string envelopePath(const std::string& lab, const TestSpec& t, const std::string& side) {
    std::string file = goldenFile(t);
    return projectRoot() + "/autograder/golden/" + lab + "/lod/" + file.substr(0, file.size() - 4) + "-" + side +
           ".png";
}

GoldenImages loadGolden(const GradedRender& g) {
    GoldenImages out;
    out.image = loadImage(g.goldenPath);
    std::string low = envelopePath(g.lab, g.test, "low"), high = envelopePath(g.lab, g.test, "high");
    bool envelope = fs::is_regular_file(low) && fs::is_regular_file(high);
    out.low = envelope ? loadImage(low) : out.image;
    out.high = envelope ? loadImage(high) : out.image;
    return out;
}

GradedRender gradedRender(const Lab& lab, const TestSpec& test) {
    GradedRender g;
    g.lab = lab.id;
    g.name = test.name;
    g.scenePath = lab.scenePath(test.name);
    g.scene = loadScene(g.scenePath);
    g.step = lab.stepFor(g.scene, test.step);
    g.goldenPath = goldenPath(lab.id, test);
    g.test = test;
    return g;
}

GradedRender gradedRender(const Lab& lab, const std::string& scene, int step) {
    std::string name = fs::path(scene).stem().string(), path = lab.scenePath(scene);
    std::error_code ec;
    // A scene file elsewhere that shares a graded scene's name is not that scene.
    bool inLab = fs::equivalent(path, lab.scenePath(name), ec);
    if (inLab && fs::exists(planPath(projectRoot(), lab.id))) {
        TestPlan plan = loadPlan(planPath(projectRoot(), lab.id));
        for (const TestSpec& t : plan.tests) {
            if (t.kind != "image" || t.name != name) continue;
            GradedRender g = gradedRender(lab, t);
            if (step <= 0 || g.step == step) return g;
        }
    }
    GradedRender g;
    g.lab = lab.id;
    g.name = name;
    g.scenePath = path;
    g.scene = loadScene(g.scenePath);
    g.step = lab.stepFor(g.scene, step);
    return g;
}

std::string goldenFor(const Lab& lab, const std::string& scene, int step) {
    GradedRender g = gradedRender(lab, scene, step);
    return g.graded() && g.step == step ? g.goldenPath : "";
}

Image renderGraded(const GradedRender& g, const Lab& lab, ProgramCache& programs, float lodShift) {
    Scene scene = g.scene;
    scene.format = g.format;
    for (TextureDesc& t : scene.textures) t.sampler.lodBias += lodShift;
    return renderScene(scene, lab, programs, g.step);
}

}  // namespace texmap
