#include "autograder/goldens.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>

#include "autograder/compare.h"
#include "autograder/functions.h"
#include "autograder/glsl_source.h"
#include "autograder/graded.h"
#include "autograder/isolate.h"
#include "autograder/mistakes.h"
#include "autograder/probe.h"
#include "autograder/result_formats.h"
#include "autograder/source_checks.h"
#include "autograder/submission.h"
#include "framework/context.h"
#include "framework/error.h"
#include "framework/files.h"
#include "framework/renderer.h"

namespace texmap {

namespace fs = std::filesystem;

std::string sceneHash(const std::string& scenePath) {
    Scene scene = loadScene(scenePath);
    std::vector<std::string> files = {scenePath};
    for (const auto& t : scene.textures)
        if (!t.file.empty()) files.push_back(t.file);
    return hashFiles(files);
}

// Of the code only: a comment reworded (a contract) changes no image.
std::string shaderHash(const Lab& lab, const std::string& shaderDir) {
    ProgramFiles p = lab.programFiles(shaderDir);
    std::vector<std::string> files = p.vertex;
    files.insert(files.end(), p.fragment.begin(), p.fragment.end());
    std::string code;
    for (const std::string& f : files)
        code += fs::path(f).filename().string() + "\n" + stripComments(readTextFile(f)) + "\n";
    return hashBytes(code);
}

std::string manifestPath(const std::string& lab) {
    return projectRoot() + "/autograder/golden/" + lab + "/manifest.json";
}

// Each known mistake's signature (mistakes.h): its images where it fails an
// image test, and its first wrong cases of each function test.
static void writeMistakeSignatures(const Lab& lab, const TestPlan& plan, int& count) {
    fs::remove_all(projectRoot() + "/autograder/golden/" + lab.id + "/mistakes");
    nlohmann::json all = nlohmann::json::object();
    fs::path dir = fs::temp_directory_path() / ("texmap-mistake-" + std::to_string(getpid()));
    for (const SolutionChange& m : loadMistakes(lab)) {
        // Its hints are not recorded: the grader reads them from the
        // mistake's file, so rewording one needs no new signatures.
        nlohmann::json sig = {{"fails", nlohmann::json::array()},
                              {"functions", nlohmann::json::object()},
                              {"groups", nlohmann::json::object()}};
        fs::remove_all(dir);
        writeMistake(lab, m, shaderDir(lab, true, ""), dir.string());
        ProgramCache programs(lab.programFiles(dir.string()));  // a mistake that does not compile is a bug here
        for (const TestSpec& t : plan.tests) {
            if (t.kind == "image") {
                GradedRender g = gradedRender(lab, t);
                Image image = renderGraded(g, lab, programs);
                GoldenImages golden = loadGolden(g);
                if (passes(compareImages(image, golden.low, golden.high, t.fail), t.failPercent, t.hardFail)) continue;
                std::string path = mistakeImagePath(lab.id, m.name, t);
                saveImage(image, path);
                sig["fails"].push_back(t.id());
                // Of the file as a grader will read it (8 bits), rounded to 6 decimals.
                nlohmann::json means = nlohmann::json::array();
                for (double v : blockMeans(loadImage(path))) means.push_back(std::round(v * 1e6) / 1e6);
                sig["blocks"][t.id()] = means;
                count++;
                continue;
            }
            const FunctionSuite* suite = findFunctionSuite(lab.id, t.name);
            if (!suite) throw Error(where(plan.path, t.line) + "no function suite '" + t.name + "'");
            // As the grader runs it: with the course's own versions of the
            // other functions it calls, so a mistake shows in its own test.
            std::vector<std::string> isolatedFrom;
            Program probe = isolatedProbe(lab, plan, *suite, dir.string(), isolatedFrom);
            const auto& [cases, out, check] = runSuite(*suite, probe, t.tolerance);
            if (!check.wrong) continue;
            sig["functions"][t.name] = recordWrongOutputs(out, check);
            sig["fails"].push_back(t.id());
            // Every group it gets a case of wrong: what a handout may say it catches.
            std::set<std::string> groups;
            for (size_t i = 0; i < cases.size(); ++i)
                if (check.caseWrong[i]) groups.insert(cases[i].group);
            sig["groups"][t.name] = groups;
        }
        all[m.name] = sig;
    }
    fs::remove_all(dir);
    writeFileAtomic(signaturesPath(lab.id), nlohmann::json{{"lab", lab.id}, {"mistakes", all}}.dump(1) + "\n");
}

// Per channel the smallest and the largest of the golden and the solution's
// renders with lambda shifted (graded.h); written only where a shift changes
// a pixel at 8 bits.
static void writeEnvelope(const GradedRender& g, const Lab& lab, ProgramCache& programs, const Image& golden) {
    Image low = golden, high = golden;
    for (float shift : kLodEnvelopeShifts) {
        Image shifted = renderGraded(g, lab, programs, shift);
        for (size_t i = 0; i < low.pixels.size(); ++i) {
            low.pixels[i] = std::min(low.pixels[i], shifted.pixels[i]);
            high.pixels[i] = std::max(high.pixels[i], shifted.pixels[i]);
        }
    }
    if (largestDifference(low, high) <= 0.5 / 255) return;
    saveImage(low, envelopePath(lab.id, g.test, "low"));
    saveImage(high, envelopePath(lab.id, g.test, "high"));
}

int makeGoldens(const std::string& backend, const std::vector<std::string>& labs) {
    preferQuickCompiles();  // as the grader compiles what it compares with them
    auto context = createHeadless(parseBackend(backend));
    int count = 0;
    for (const TestPlan& plan : loadPlans(projectRoot())) {
        if (!labs.empty() && std::find(labs.begin(), labs.end(), plan.lab) == labs.end()) continue;
        const Lab& lab = findLab(plan.lab);
        std::string solution = shaderDir(lab, true, "");
        ProgramCache programs(lab.programFiles(solution));
        fs::remove_all(projectRoot() + "/autograder/golden/" + lab.id + "/lod");
        nlohmann::json manifest = {{"lab", lab.id},
                                   {"renderer", context->info().renderer},
                                   {"shader_hash", shaderHash(lab, solution)},
                                   {"images", nlohmann::json::object()}};
        for (const TestSpec& t : plan.tests) {
            if (t.kind != "image") continue;
            GradedRender g = gradedRender(lab, t);
            Image image = renderGraded(g, lab, programs);  // the grader's own path: float, 8 bits on saving
            if (long bad = countNonFinite(image))
                throw Error(where(g.scenePath) + "the solution renders " + std::to_string(bad) + " NaN/Inf pixels");
            saveImage(image, g.goldenPath);
            writeEnvelope(g, lab, programs, image);
            manifest["images"][goldenFile(t)] = {{"scene", t.name},
                                                 {"step", g.step},
                                                 {"scene_hash", sceneHash(g.scenePath)},
                                                 {"visibility", t.visibility}};
            const std::string& out = g.goldenPath;
            std::printf("%s\n", fs::relative(out, projectRoot()).c_str());
            count++;
        }
        manifest["mistakes_hash"] = mistakesHash(lab);
        manifest["stubs"] = recordStubs(lab);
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
        // Where solutions/ is, labs/ holds the shipped stubs (not a student's work).
        if (fs::is_directory(solution) && manifest.value("stubs", nlohmann::json()) != recordStubs(lab))
            stale.push_back(lab.id + ": the stubs changed since their bodies were recorded");
        if (fs::is_directory(projectRoot() + "/autograder/mistakes/" + lab.id) &&
            manifest.value("mistakes_hash", "") != mistakesHash(lab))
            stale.push_back(lab.id + ": known mistakes changed since their signatures were made");
        for (const TestSpec& t : plan.tests) {
            if (t.kind != "image") continue;
            std::string file = goldenFile(t);
            if (!fs::is_regular_file(goldenPath(lab.id, t)) || !manifest["images"].contains(file)) {
                stale.push_back(lab.id + "/" + file + ": missing");
                continue;
            }
            if (manifest["images"][file].value("scene_hash", "") != sceneHash(lab.scenePath(t.name)))
                stale.push_back(lab.id + "/" + file + ": scene changed since the golden was made");
        }
    }
    return stale;
}

}  // namespace texmap
