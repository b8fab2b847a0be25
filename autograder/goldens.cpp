#include "goldens.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>

#include "context.h"
#include "error.h"
#include "formats.h"
#include "renderer.h"
#include "submission.h"

namespace texmap {

namespace fs = std::filesystem;

std::string goldenPath(const std::string& lab, const TestSpec& t) {
    return projectRoot() + "/autograder/golden/" + lab + "/" + t.name + (t.step ? "@" + std::to_string(t.step) : "") + ".png";
}

std::string sceneHash(const std::string& scenePath) {
    Scene scene = loadScene(scenePath);
    std::vector<std::string> files = {scenePath};
    for (const auto& t : scene.textures)
        if (!t.file.empty()) files.push_back(t.file);
    return hashFiles(files);
}

std::string shaderHash(const Lab& lab, const std::string& shaderDir) {
    ProgramFiles p = lab.programFiles(shaderDir);
    std::vector<std::string> files = p.vertex;
    files.insert(files.end(), p.fragment.begin(), p.fragment.end());
    return hashFiles(files);
}

static std::string manifestPath(const std::string& lab) {
    return projectRoot() + "/autograder/golden/" + lab + "/manifest.json";
}

int makeGoldens(const std::string& backend, const std::vector<std::string>& labs) {
    auto context = createHeadless(parseBackend(backend));
    int count = 0;
    for (const TestPlan& plan : loadPlans(projectRoot())) {
        if (!labs.empty() && std::find(labs.begin(), labs.end(), plan.lab) == labs.end()) continue;
        const Lab& lab = findLab(plan.lab);
        std::string solution = shaderDir(lab, true, "");
        Program program = loadProgram(lab.programFiles(solution));
        nlohmann::json manifest = {{"lab", lab.id}, {"renderer", context->info().renderer},
                                   {"shader_hash", shaderHash(lab, solution)}, {"images", nlohmann::json::object()}};
        for (const TestSpec& t : plan.tests) {
            if (t.kind != "image") continue;
            std::string scenePath = lab.folder() + "/scenes/" + t.name + ".toml";
            Scene scene = loadScene(scenePath);
            int step = t.step ? t.step : (scene.step ? scene.step : lab.lastStep());
            scene.format = ColorFormat::RGBA32F;  // the grader's own path: float, then 8 bits on saving
            OIIO::ImageBuf image = renderScene(scene, lab, program, step);
            if (long bad = countNonFinite(image))
                throw Error(where(scenePath) + "the solution renders " + std::to_string(bad) + " NaN/Inf pixels");
            std::string out = goldenPath(lab.id, t);
            saveImage(image, out);
            manifest["images"][fs::path(out).filename().string()] = {
                {"scene", t.name}, {"step", step}, {"scene_hash", sceneHash(scenePath)}, {"visibility", t.visibility}};
            std::printf("%s\n", fs::relative(out, projectRoot()).c_str());
            count++;
        }
        writeFileAtomic(manifestPath(lab.id), manifest.dump(2) + "\n");
    }
    return count;
}

std::vector<std::string> staleGoldens() {
    std::vector<std::string> stale;
    for (const TestPlan& plan : loadPlans(projectRoot())) {
        const Lab& lab = findLab(plan.lab);
        nlohmann::json manifest;
        try {
            manifest = nlohmann::json::parse(readTextFile(manifestPath(lab.id)));
        } catch (const std::exception&) {
            stale.push_back(lab.id + ": no golden manifest (run texmap goldens)");
            continue;
        }
        std::string solution = shaderDir(lab, true, "");
        if (fs::is_directory(solution) && manifest.value("shader_hash", "") != shaderHash(lab, solution))
            stale.push_back(lab.id + ": shaders changed since the goldens were made");
        for (const TestSpec& t : plan.tests) {
            if (t.kind != "image") continue;
            std::string file = fs::path(goldenPath(lab.id, t)).filename().string();
            if (!fs::is_regular_file(goldenPath(lab.id, t)) || !manifest["images"].contains(file)) {
                stale.push_back(lab.id + "/" + file + ": missing");
                continue;
            }
            std::string scenePath = lab.folder() + "/scenes/" + t.name + ".toml";
            if (manifest["images"][file].value("scene_hash", "") != sceneHash(scenePath))
                stale.push_back(lab.id + "/" + file + ": scene changed since the golden was made");
        }
    }
    return stale;
}

}  // namespace texmap
