// The inspector (render --inspect, the window's right click): for a fixed
// pixel of a scene per lab, its numbers are the probe's outputs for the
// student's functions and agree with the double-precision lecture formulas
// within the function tests' tolerances; the ray it draws ends on the
// picture at the xy it reports; bad requests get a clear message.
#include "autograder/inspect.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <glm/gtc/matrix_inverse.hpp>
#include <nlohmann/json.hpp>
#include <regex>

#include "autograder/mistakes.h"
#include "autograder/plan.h"
#include "autograder/probe.h"
#include "autograder/reference/picture_reference.h"
#include "autograder/tests/grader_test_util.h"
#include "framework/context.h"
#include "framework/error.h"
#include "framework/tests/test_util.h"

namespace texmap {
namespace {

using glm::dvec3;

const std::string kRoot = TEXMAP_SOURCE_DIR;

struct Inspected {
    Scene scene;
    Inspection found;
};

Inspected inspectScene(const std::string& labId, const std::string& sceneName, int step, int x, int y,
                       bool solution = true) {
    const Lab& lab = findLab(labId);
    Inspected out{loadScene(lab.folder() + "/scenes/" + sceneName + ".toml"), {}};
    InspectRequest q;
    q.scene = &out.scene, q.step = step, q.x = x, q.y = y;
    q.shaders = shaderDir(lab, solution, ""), q.solution = solution;
    out.found = inspectPixel(lab, q);
    return out;
}

const InspectedQuantity& row(const Inspection& in, const std::string& name) {
    for (const InspectedQuantity& q : in.quantities)
        if (q.name == name) return q;
    static InspectedQuantity none;
    ADD_FAILURE() << "no row \"" << name << "\" in\n" << inspectionText(in);
    return none;
}

dvec3 vec(const InspectedQuantity& q) {
    return q.yours.size() >= 3 ? dvec3(q.yours[0], q.yours[1], q.yours[2]) : dvec3(0);
}

// The plan's tolerance for a function test, as grading adds it to each case's own.
double planTolerance(const std::string& lab, const std::string& function) {
    for (const TestSpec& t : loadPlan(planPath(kRoot, lab)).tests)
        if (t.kind == "function" && t.name == function) return t.tolerance;
    ADD_FAILURE() << "no function test " << function << " in " << lab;
    return 0;
}

// One case through the function test's own probe, with these inputs.
Outputs probe(const std::string& labId, const std::string& suiteLab, const std::string& function,
              std::vector<Value> in) {
    const Lab& lab = findLab(labId);
    const FunctionSuite* suite = findFunctionSuite(suiteLab, function);
    EXPECT_NE(suite, nullptr) << function;
    if (!suite) return {};
    Program program = compileProbe(lab, *suite, shaderDir(lab, true, ""));
    FunctionCase c;
    c.in = std::move(in);
    return runProbe(*suite, program, {c})[0];
}

TEST(Inspect, TheMirrorsNumbersAreTheProbesAndTheLecturesAndItsRayEndsAtTheReportedHit) {
    if (!test::haveSolutions()) GTEST_SKIP() << "no solutions/ here";
    auto context = createHeadless();
    Inspected in = inspectScene("03-mirror", "mirror", 7, 96, 108);
    ASSERT_TRUE(in.found.error.empty()) << in.found.error;
    ASSERT_TRUE(in.found.covered);
    const dvec3 n = vec(row(in.found, "n = surfaceNormal(nModel)")), v = vec(row(in.found, "v = unitTowards(p, eye)"));
    const dvec3 r = vec(row(in.found, "r = reflectEye(n, v)")),
                p = vec(row(in.found, "p (model space, as interpolated)"));
    // The probe's own answer for these inputs.
    Outputs probed = probe("03-mirror", "03-mirror", "reflectEye", {glm::vec3(n), glm::vec3(v)});
    ASSERT_EQ(probed.size(), 3u);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(float(probed[size_t(k)]), float(r[k]));
    // The lecture's r = 2 (n . v) n - v in double, within the test's tolerance (and float rounding).
    const dvec3 want = 2 * glm::dot(n, v) * n - v;
    const double tolerance = planTolerance("03-mirror", "reflectEye") + 1e-6;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(r[k], want[k], tolerance) << k;
    // The hit in double, from the scene as the reference hangs the picture.
    const Scene& scene = in.scene;
    std::vector<PictureRef> pictures = picturesOf(scene, glm::dmat4(scene.objects[0].model2world));
    Hit hit = intersect(pictures[0], p, r);
    ASSERT_GE(hit.s, 0);
    const InspectedQuantity& s = row(in.found, "picture 1: s");
    const InspectedQuantity& xy = row(in.found, "picture 1: xy");
    ASSERT_EQ(xy.yours.size(), 2u);
    const double hitTolerance = planTolerance("03-mirror", "intersectPicture") + 1e-4;
    EXPECT_NEAR(s.yours[0], hit.s, hitTolerance);
    EXPECT_NEAR(xy.yours[0], hit.xy.x, hitTolerance);
    EXPECT_NEAR(xy.yours[1], hit.xy.y, hitTolerance);
    EXPECT_EQ(row(in.found, "nearest hit (nearer)").yours, std::vector<double>{1});
    // The drawn ray: from p, ending where xy is on the picture, which is p + s r.
    const InspectedSegment* ray = nullptr;
    for (const InspectedSegment& seg : in.found.segments)
        if (seg.label == "p + s r") ray = &seg;
    ASSERT_NE(ray, nullptr);
    const glm::dmat4 model2world(scene.objects[0].model2world);
    const dvec3 alongRay = dvec3(model2world * glm::dvec4(p + s.yours[0] * r, 1));
    EXPECT_LT(glm::length(dvec3(ray->to) - alongRay), 1e-3);
    EXPECT_LT(glm::length(dvec3(ray->from) - dvec3(model2world * glm::dvec4(p, 1))), 1e-5);
    for (const InspectedCheck& c : in.found.checks) EXPECT_TRUE(c.holds) << c.what << ": " << c.detail;
}

TEST(Inspect, TheStonesPathFollowsSnellAndTheLecturesSchlick) {
    if (!test::haveSolutions()) GTEST_SKIP() << "no solutions/ here";
    auto context = createHeadless();
    Inspected in = inspectScene("04-diamond", "diamond", 5, 80, 73);
    ASSERT_TRUE(in.found.error.empty()) << in.found.error;
    ASSERT_TRUE(in.found.covered);
    const double index = 2.4;
    const dvec3 n = vec(row(in.found, "n = surfaceNormal(nModel)")), v = vec(row(in.found, "v = unitTowards(p, eye)"));
    const dvec3 refracted = vec(row(in.found, "v' = refractLecture(v, n, 1/index)"));
    // The lecture's v' = -eta (v - (n.v) n) - sqrt(1 - eta^2 (1 - (n.v)^2)) n, eta = 1/index, in double.
    const double eta = 1 / index, c = glm::dot(n, v);
    const dvec3 want = -eta * (v - c * n) - std::sqrt(1 - eta * eta * (1 - c * c)) * n;
    const double tolerance = planTolerance("04-diamond", "refractLecture") + 1e-5;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(refracted[k], want[k], tolerance) << k;
    Outputs probed = probe("04-diamond", "04-diamond", "refractLecture", {glm::vec3(v), glm::vec3(n), float(eta)});
    for (int k = 0; k < 3; ++k) EXPECT_EQ(float(probed[size_t(k)]), float(refracted[k]));
    // Schlick: R0 + (1 - R0)(1 - c)^5, R0 = ((1 - eta) / (1 + eta))^2.
    const double r0 = std::pow((1 - eta) / (1 + eta), 2), schlick = r0 + (1 - r0) * std::pow(1 - c, 5);
    EXPECT_NEAR(row(in.found, "schlick(c, 1/index)").yours[0], schlick, planTolerance("04-diamond", "schlick") + 1e-5);
    // The path leaves the stone, and each exit's angle is stated against the critical angle.
    bool leaves = false;
    for (const InspectedQuantity& q : in.found.quantities)
        if (q.name.find(": angle to the normal") != std::string::npos) {
            EXPECT_NE(q.note.find("critical 24.62 deg"), std::string::npos) << q.note;
            leaves |= q.note.find("leaves") != std::string::npos;
        }
    EXPECT_TRUE(leaves) << inspectionText(in.found);
    for (const InspectedCheck& check : in.found.checks) EXPECT_TRUE(check.holds) << check.what << ": " << check.detail;
}

TEST(Inspect, TheFootprintsLambdaAndTexelsAreTheLecturesForTheSolution) {
    if (!test::haveSolutions()) GTEST_SKIP() << "no solutions/ here";
    auto context = createHeadless();
    Inspected in = inspectScene("01-filters", "plane", 5, 128, 150);
    ASSERT_TRUE(in.found.error.empty()) << in.found.error;
    const std::vector<double>& uv = row(in.found, "uv (as interpolated)").yours;
    const std::vector<double>& texels = row(in.found, "the same in level-0 texels").yours;
    ASSERT_EQ(uv.size(), 2u);
    ASSERT_EQ(texels.size(), 4u);
    // The lecture's lambda = log2(rho), rho the longer footprint edge in texels (bias 0 here).
    const double rho = std::max(std::hypot(texels[0], texels[1]), std::hypot(texels[2], texels[3]));
    EXPECT_NEAR(row(in.found, "lambda = levelOfDetail(dFdx, dFdy, size, bias)").yours[0], std::log2(rho),
                planTolerance("01-filters", "levelOfDetail") + 1e-4);
    // NEAREST on the 128x128 texture under REPEAT: texel floor(uv * 128) mod 128.
    const std::vector<double>& nearest = row(in.found, "NEAREST at level 0 reads texel (i, j)").yours;
    ASSERT_EQ(nearest.size(), 2u);
    auto wrapped = [](double c) { return std::fmod(std::floor(c * 128), 128.0); };
    EXPECT_NEAR(nearest[0], wrapped(uv[0]), 1e-3);
    EXPECT_NEAR(nearest[1], wrapped(uv[1]), 1e-3);
}

TEST(Inspect, TheStubsValuesDifferFromTheSolutionsAndTheirChecksFail) {
    if (!test::haveSolutions()) GTEST_SKIP() << "no solutions/ here";
    auto context = createHeadless();
    Inspected in = inspectScene("03-mirror", "mirror", 7, 96, 108, false);
    ASSERT_TRUE(in.found.error.empty()) << in.found.error;
    const InspectedQuantity& r = row(in.found, "r = reflectEye(n, v)");
    EXPECT_TRUE(r.differs);
    EXPECT_FALSE(r.solution.empty());
    bool failed = false;
    for (const InspectedCheck& c : in.found.checks) failed |= !c.holds;
    EXPECT_TRUE(failed) << inspectionText(in.found);
    EXPECT_NE(inspectionText(in.found).find("DIFFERS, solution"), std::string::npos);
}

TEST(Inspect, RenderInspectPrintsTextOrJsonAndRefusesABadPixel) {
    test::TempDir temp;
    const std::string& dir = temp.path;
    const std::string cmd = std::string(TEXMAP_BINARY) + " render 03-mirror mirror --step 7 ";
    ASSERT_EQ(test::run(cmd + "--inspect 96,108 --json > " + dir + "/out.json"), 0);
    nlohmann::json j = nlohmann::json::parse(test::readFile(dir + "/out.json"));
    EXPECT_EQ(j["x"], 96);
    EXPECT_EQ(j["y"], 108);
    EXPECT_TRUE(j["covered"].get<bool>());
    EXPECT_GE(j["quantities"].size(), 8u);
    EXPECT_FALSE(j["checks"].empty());
    EXPECT_EQ(test::run(cmd + "--inspect 500,5 > " + dir + "/far.txt 2>&1"), 1);
    EXPECT_NE(test::readFile(dir + "/far.txt").find("pixel (500, 5) is outside the 192x192 image"), std::string::npos)
        << test::readFile(dir + "/far.txt");
    EXPECT_EQ(test::run(cmd + "--inspect 96x108 > " + dir + "/bad.txt 2>&1"), 1);
    EXPECT_NE(test::readFile(dir + "/bad.txt").find("is not a pixel X,Y"), std::string::npos)
        << test::readFile(dir + "/bad.txt");
    EXPECT_EQ(test::run(cmd + "> " + dir + "/none.txt 2>&1"), 1);
    EXPECT_NE(test::readFile(dir + "/none.txt").find("give -o FILE"), std::string::npos);
}

// At the seam, the inspector says which candidate the folder's own
// sampleSeamless filtered by: the twin for the solution, u's own for a known
// mistake that never takes the twin.
TEST(Inspect, AtTheSeamItSaysWhichCandidateSampleSeamlessFilteredBy) {
    if (!test::haveSolutions()) GTEST_SKIP() << "no solutions/ here";
    auto context = createHeadless();
    const Lab& lab = findLab("02-faces");
    Inspected solution = inspectScene("02-faces", "seam", 5, 74, 80);
    EXPECT_NE(row(solution.found, "sampleSeamless's colour, off a lookup by u and by the twin").note.find("the twin's"),
              std::string::npos)
        << inspectionText(solution.found);
    test::TempDir dir;
    for (const SolutionChange& m : loadMistakes(lab))
        if (m.name == "seam-unfixed") writeMistake(lab, m, shaderDir(lab, true, ""), dir.path + "/02-faces");
    Scene scene = loadScene(lab.folder() + "/scenes/seam.toml");
    InspectRequest q;
    q.scene = &scene, q.step = 5, q.x = 74, q.y = 80, q.shaders = dir.path + "/02-faces";
    Inspection mistake = inspectPixel(lab, q);
    const InspectedQuantity& chosen = row(mistake, "sampleSeamless's colour, off a lookup by u and by the twin");
    EXPECT_NE(chosen.note.find("u's own"), std::string::npos) << inspectionText(mistake);
    EXPECT_TRUE(chosen.differs);
}

// Every decimal number in `text`, with the handouts' minus sign read as one;
// "section 2.2" is a reference, not a number.
std::vector<std::pair<double, int>> decimals(std::string text) {
    for (size_t at; (at = text.find("\xe2\x88\x92")) != std::string::npos;) text.replace(at, 3, "-");
    std::vector<std::pair<double, int>> out;
    std::regex number("-?[0-9]+\\.([0-9]+)");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), number); it != std::sregex_iterator(); ++it) {
        const size_t at = size_t(it->position());
        if (at >= 8 && text.compare(at - 8, 8, "section ") == 0) continue;
        if (at > 0 && (std::isalnum(static_cast<unsigned char>(text[at - 1])) || text[at - 1] == '.')) continue;
        out.emplace_back(std::stod(it->str()), int((*it)[1].length()));
    }
    return out;
}

// Every number the inspector printed: the values, and those in its notes and checks.
std::vector<double> printed(const nlohmann::json& j) {
    std::vector<double> out;
    auto fromText = [&](const std::string& t) {
        for (auto [v, digits] : decimals(t)) out.push_back(v);
    };
    for (const auto& q : j["quantities"]) {
        for (double v : q["yours"]) out.push_back(v);
        if (q.contains("note")) fromText(q["note"]);
    }
    for (const auto& c : j["checks"]) fromText(c["detail"]);
    return out;
}

// Each handout's worked example is what `render --inspect` prints with the
// solution: every number in the paragraph that gives the command is one it
// prints, to the digits written. Nothing in it is computed by hand.
TEST(Inspect, EachHandoutsWorkedExampleIsWhatRenderInspectPrints) {
    if (!test::haveSolutions()) GTEST_SKIP() << "no solutions/ here";
    for (const Lab& lab : allLabs()) {
        const std::string md = test::readFile(kRoot + "/docs/labs/" + lab.id + ".md");
        test::TempDir dir;
        std::smatch m;
        if (std::regex_search(md, m, std::regex("Save this as `q.toml`:\\s*```toml\\n([^`]*)```")))
            std::ofstream(dir.path + "/q.toml") << m[1];
        int examples = 0;
        size_t start = 0;
        while (start < md.size()) {
            size_t end = md.find("\n\n", start);
            if (end == std::string::npos) end = md.size();
            const std::string paragraph = md.substr(start, end - start);
            start = end + 2;
            std::smatch c;
            if (!std::regex_search(paragraph, c, std::regex("`\\./texmap (render [^`]*--inspect [0-9]+,[0-9]+)`")))
                continue;
            examples++;
            const std::string command = std::regex_replace(c[1].str(), std::regex("\\s+"), " ");
            ASSERT_EQ(test::run("cd " + dir.path + " && " + TEXMAP_BINARY + " " + command +
                                " --solution --json > out.json 2> err.txt"),
                      0)
                << command << ": " << test::readFile(dir.path + "/err.txt");
            const std::vector<double> values = printed(nlohmann::json::parse(test::readFile(dir.path + "/out.json")));
            std::string text = paragraph;
            text.erase(size_t(c.position()), size_t(c.length()));  // the command's own numbers
            for (auto [number, digits] : decimals(text)) {
                const double half = 0.5 * std::pow(10.0, -digits) * 1.0001;
                bool found =
                    std::any_of(values.begin(), values.end(), [&](double v) { return std::fabs(v - number) <= half; });
                EXPECT_TRUE(found) << lab.id << ": " << number << " in the example of `" << command
                                   << "` is not what it prints";
            }
        }
        EXPECT_GE(examples, 1) << lab.id << "'s handout has no worked example from render --inspect";
    }
}

}  // namespace
}  // namespace texmap
