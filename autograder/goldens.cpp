#include "goldens.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "context.h"
#include "error.h"
#include "compare.h"
#include "formats.h"
#include "functions.h"
#include "mistakes.h"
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

// Each known mistake's signature (mistakes.h): its images where it fails an
// image test, and its first wrong cases of each function test.
static void writeMistakeSignatures(const Lab& lab, const TestPlan& plan, int& count) {
    fs::remove_all(projectRoot() + "/autograder/golden/" + lab.id + "/mistakes");
    nlohmann::json all = nlohmann::json::object();
    fs::path dir = fs::temp_directory_path() / ("texmap-mistake-" + std::to_string(getpid()));
    for (const Mistake& m : loadMistakes(lab)) {
        nlohmann::json sig = {{"hint", m.hint}, {"fails", nlohmann::json::array()}, {"functions", nlohmann::json::object()}};
        fs::remove_all(dir);
        writeMistake(lab, m, shaderDir(lab, true, ""), dir.string());
        Program program = loadProgram(lab.programFiles(dir.string()));  // a mistake that does not compile is a bug here
        for (const TestSpec& t : plan.tests) {
            if (t.kind == "image") {
                std::string scenePath = lab.folder() + "/scenes/" + t.name + ".toml";
                Scene scene = loadScene(scenePath);
                int step = t.step ? t.step : (scene.step ? scene.step : lab.lastStep());
                scene.format = ColorFormat::RGBA32F;
                OIIO::ImageBuf image = renderScene(scene, lab, program, step);
                if (passes(compareImages(image, loadImage(goldenPath(lab.id, t)), t.fail), t.failPercent, t.hardFail))
                    continue;
                saveImage(image, mistakeImagePath(lab.id, m.name, t));
                sig["fails"].push_back(t.id());
                count++;
                continue;
            }
            const FunctionSuite* suite = findFunctionSuite(lab.id, t.name);
            if (!suite) throw Error(where(plan.path, t.line) + "no function suite '" + t.name + "'");
            std::vector<FunctionCase> cases = suite->cases();
            Program probe = compileProbe(lab, *suite, dir.string());
            std::vector<glm::vec4> out = runProbe(*suite, probe, cases);
            nlohmann::json wrong = nlohmann::json::array();
            for (size_t i = 0; i < cases.size() && wrong.size() < 32; ++i) {
                bool bad = false;
                for (int k = 0; k < suite->components; ++k)
                    bad |= !(std::fabs(out[i][k] - cases[i].expected[k]) <= t.tolerance + cases[i].tolerance);
                if (bad) wrong.push_back({i, {out[i].x, out[i].y, out[i].z, out[i].w}});
            }
            if (wrong.empty()) continue;
            sig["functions"][t.name] = wrong;
            sig["fails"].push_back(t.id());
        }
        all[m.name] = sig;
    }
    fs::remove_all(dir);
    writeFileAtomic(signaturesPath(lab.id), nlohmann::json{{"lab", lab.id}, {"mistakes", all}}.dump(1) + "\n");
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
        manifest["mistakes_hash"] = mistakesHash(lab);
        writeMistakeSignatures(lab, plan, count);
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
        if (fs::is_directory(projectRoot() + "/autograder/mistakes/" + lab.id) &&
            manifest.value("mistakes_hash", "") != mistakesHash(lab))
            stale.push_back(lab.id + ": known mistakes changed since their signatures were made");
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
