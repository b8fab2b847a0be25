// The labs in a browser (web/): the site ./texmap web builds, loaded in
// Debian's headless chromium on SwiftShader, against the native program.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include "autograder/compare.h"
#include "autograder/graded.h"
#include "autograder/grader.h"
#include "autograder/mistakes.h"
#include "autograder/plan.h"
#include "autograder/tests/grader_test_util.h"
#include "framework/camera.h"
#include "framework/format.h"
#include "framework/image.h"
#include "framework/lab.h"
#include "framework/renderer.h"

namespace texmap {
namespace {

namespace fs = std::filesystem;
const std::string kRoot = TEXMAP_SOURCE_DIR;

// The site, built (or brought up to date) once per test process.
void buildSite() {
    static bool built = false;
    if (built) return;
    ASSERT_EQ(test::run(kRoot + "/texmap web > /dev/null 2>&1"), 0) << "./texmap web failed: run it to see why";
    built = true;
}

// web/site.py serving the site with the test's /test/ answers, for as long as it lives.
struct Server {
    test::TempDir dir;
    std::string url, results = dir.path + "/results";
    int pid = 0;
    explicit Server(const std::string& submissions = "") {
        fs::create_directories(results);
        const std::string said = dir.path + "/address";
        const std::string more = submissions.empty() ? "" : " --submissions " + submissions;
        test::run(
            format("python3 %s/web/site.py serve %s/build/web --port 0 --test %s --solutions %s%s > %s 2>&1 & "
                   "echo $! > %s/pid",
                   kRoot.c_str(), kRoot.c_str(), results.c_str(), kRoot.c_str(), more.c_str(), said.c_str(),
                   dir.path.c_str()));
        pid = std::stoi(test::readFile(dir.path + "/pid"));
        for (int i = 0; i < 100 && url.empty(); ++i) {
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
            std::string text = test::readFile(said);
            if (text.rfind("http://", 0) == 0) url = text.substr(0, text.find('\n'));
        }
    }
    ~Server() {
        if (pid > 0) test::run("kill " + std::to_string(pid));
    }
    // Loads the page with `query` in chromium until it reports "done".
    nlohmann::json load(const std::string& query) {
        const std::string profile = dir.path + "/profile";
        const int status = test::run(
            format("timeout 300 chromium --headless=new --no-sandbox --use-gl=angle --use-angle=swiftshader "
                   "--enable-unsafe-swiftshader --user-data-dir=%s --window-size=1280,720 --virtual-time-budget=240000 "
                   "--dump-dom '%sindex.html?%s' > %s/dom.html 2> %s/chromium.log",
                   profile.c_str(), url.c_str(), query.c_str(), dir.path.c_str(), dir.path.c_str()));
        EXPECT_EQ(status, 0) << "chromium: " << dir.path << "/chromium.log";
        const std::string done = test::readFile(results + "/done");
        EXPECT_FALSE(done.empty()) << "the page never reported; its console is in chromium's log";
        return done.empty() ? nlohmann::json::object() : nlohmann::json::parse(done);
    }
};

// The native picture a page's render is held to: the golden where the plan
// grades the scene at that step; else, or with `asPage` (WebGL 2's rules,
// gl.h), the solution rendered natively as graded, with the same LOD
// envelope a golden has.
GoldenImages nativeReference(const GradedRender& g, const Lab& lab, bool asPage) {
    if (!asPage && g.graded()) return loadGolden(g);
    setWebGlRules(asPage);
    ProgramCache programs(lab.programFiles(shaderDir(lab, true, "")));
    GoldenImages r;
    r.image = r.low = r.high = renderGraded(g, lab, programs);
    for (float shift : kLodEnvelopeShifts) {
        if (!g.graded()) break;  // an ungraded step has no envelope to mirror
        Image shifted = renderGraded(g, lab, programs, shift);
        for (size_t i = 0; i < r.low.pixels.size(); ++i) {
            r.low.pixels[i] = std::min(r.low.pixels[i], shifted.pixels[i]);
            r.high.pixels[i] = std::max(r.high.pixels[i], shifted.pixels[i]);
        }
    }
    setWebGlRules(false);
    return r;
}

std::string describe(const ImageComparison& c, const TestSpec& t) {
    return percentAgainstLimit(c.failedPercent(), t.failPercent) + " of pixels over " + format("%g", t.fail) +
           format(", worst %.3f at (%d, %d), mean error %.4f", c.maxNeighbourhoodError, c.worstX, c.worstY,
                  c.meanError);
}

// `yours` with every pixel within `band` pixels of the background (in the
// native picture) taken from `native`: the picture less the object's
// silhouette, where a reflected or refracted ray turns fastest.
Image lessSilhouette(const Image& yours, const Image& native, const glm::vec4& background, int band) {
    auto isBackground = [&](int x, int y) {
        const float* p = native.at(x, y);
        for (int c = 0; c < 3; ++c)
            if (std::abs(p[c] - background[c]) > 1.5f / 255) return false;
        return true;
    };
    Image out = yours;
    for (int y = 0; y < native.height; ++y)
        for (int x = 0; x < native.width; ++x) {
            bool near = false;
            for (int dy = -band; dy <= band && !near; ++dy)
                for (int dx = -band; dx <= band && !near; ++dx) {
                    const int u = x + dx, v = y + dy;
                    near = u >= 0 && v >= 0 && u < native.width && v < native.height && isBackground(u, v);
                }
            if (near) std::copy_n(native.at(x, y), native.channels, out.at(x, y));
        }
    return out;
}
constexpr int kSilhouetteBand = 2;

// The native render under WebGL 2's rules, and again with the camera moved
// a hundredth of a pixel each way across and up, as an envelope: how much
// the picture itself changes for a move no one could see. A ray that turns
// fast (a mirror's or a stone's) lands on other texels for a change that
// small, and so it does for two renderers' rounding.
GoldenImages hundredthOfAPixel(const GradedRender& g, const Lab& lab) {
    setWebGlRules(true);
    ProgramCache programs(lab.programFiles(shaderDir(lab, true, "")));
    GoldenImages r;
    r.image = r.low = r.high = renderGraded(g, lab, programs);
    const Camera c = g.scene.camera;
    const glm::vec3 forward = glm::normalize(c.target - c.eye), right = glm::normalize(glm::cross(forward, c.up));
    const glm::vec3 up = glm::cross(right, forward);
    const float pixel =
        2 * glm::length(c.target - c.eye) * std::tan(glm::radians(c.fovyDegrees) / 2) / float(g.scene.height);
    for (glm::vec3 move : {right, -right, up, -up}) {
        GradedRender moved = g;
        moved.scene.camera.eye += move * pixel / 100.0f;
        moved.scene.camera.target += move * pixel / 100.0f;
        Image m = renderGraded(moved, lab, programs);
        for (size_t i = 0; i < r.low.pixels.size(); ++i) {
            r.low.pixels[i] = std::min(r.low.pixels[i], m.pixels[i]);
            r.high.pixels[i] = std::max(r.high.pixels[i], m.pixels[i]);
        }
    }
    setWebGlRules(false);
    return r;
}

// Steps whose picture is one renderer's result amplified, and so differs
// between renderers beyond the checks above however right the page is:
// measured between SwiftShader (the page) and llvmpipe under WebGL 2's
// rules, each held to half as much again as it was measured, so a bug still
// shows. "lab@step": why, failed percent, mean error.
struct KnownDifference {
    std::string why;
    double failedPercent, meanError;
};
const std::map<std::string, KnownDifference> kRendererShown = {
    {"01-filters@7",
     {"the hardware's trilinear filter against yours, x8: SwiftShader's filter is not llvmpipe's", 14, 0.012}},
    {"02-faces@6",
     {"texture()'s mip level where u jumps at the seam, amplified: each renderer picks its own", 2, 0.003}},
    {"03-mirror@9", {"hung pictures against the cube map, amplified: each ray's texel, to the last bit", 13, 0.012}},
    {"04-diamond@5",
     {"rays through the stone and its bubble, several refractions deep: each ray's texel, to the "
      "last bit",
      4.5, 0.006}},
};

TEST(Web, EveryStepOfEveryLabRendersInThePageAsTheNativeGolden) {
    buildSite();
    Server server;
    ASSERT_FALSE(server.url.empty()) << "web/site.py serve printed no address";
    nlohmann::json done = server.load("test=render");
    ASSERT_TRUE(done.value("ok", false)) << done.dump();
    const nlohmann::json steps = nlohmann::json::parse(test::readFile(server.results + "/steps.json"));
    size_t expected = 0;
    for (const Lab& lab : allLabs()) expected += size_t(lab.lastStep());
    ASSERT_EQ(steps.size(), expected) << "one image for each step of each lab";

    auto context = createHeadless();
    int goldens = 0;
    std::string report;
    std::set<std::string> seen;
    for (const auto& s : steps) {
        const Lab& lab = findLab(s["lab"]);
        const int step = s["step"];
        const std::string scene = s.value("scene", "");
        const std::string at = lab.id + " step " + std::to_string(step) + " (" + scene + ")";
        if (s.contains("error")) {
            ADD_FAILURE() << at << ": the page could not render it: " << s["error"];
            continue;
        }
        const Image yours = loadImage(server.results + "/" + std::string(s["image"]));
        const GradedRender g = gradedRender(lab, scene, step);
        const TestSpec& t = g.test;  // the plan's tolerances, or the grader's defaults
        goldens += g.graded();
        const GoldenImages native = nativeReference(g, lab, false);
        ImageComparison c = compareImages(yours, native.low, native.high, t.fail);
        if (passes(c, t.failPercent, t.hardFail)) continue;
        // Why it differs: first, what WebGL 2 lacks, rendered natively.
        const GoldenImages asPage = nativeReference(g, lab, true);
        ImageComparison r = compareImages(yours, asPage.low, asPage.high, t.fail);
        const std::string against = g.graded() ? "its golden" : "the native solution";
        if (passes(r, t.failPercent, t.hardFail)) {
            report += at + ": differs from " + against + " (" + describe(c, t) +
                      ") by WebGL 2's rules alone: the native render under them matches (cube maps seamless, "
                      "no LOD bias, no border colour)\n";
            continue;
        }
        // Then rays that turn fast: the silhouette left out, and the
        // picture's own change for a move of a hundredth of a pixel allowed.
        const GoldenImages moved = hundredthOfAPixel(g, lab);
        ImageComparison m = compareImages(lessSilhouette(yours, moved.image, g.scene.background, kSilhouetteBand),
                                          moved.low, moved.high, t.fail);
        if (passes(m, t.failPercent, t.hardFail)) {
            report += at + ": differs from " + against + " (" + describe(c, t) + ") only within " +
                      std::to_string(kSilhouetteBand) +
                      " pixels of the silhouette and as much as the native picture does when the camera moves a "
                      "hundredth of a pixel\n";
            continue;
        }
        const std::string keep = kRoot + "/build/web-test/" + lab.id + "-" + scene + "@" + std::to_string(step);
        fs::create_directories(kRoot + "/build/web-test");
        saveImage(yours, keep + "-page.png");
        saveImage(asPage.image, keep + "-native.png");
        saveImage(differenceImage(yours, asPage.image, 4), keep + "-difference.png");
        auto known = kRendererShown.find(lab.id + "@" + std::to_string(step));
        if (known != kRendererShown.end()) {
            seen.insert(known->first);
            report += at + ": differs (" + describe(r, t) + "), as " + known->second.why + "\n";
            EXPECT_LE(r.failedPercent(), known->second.failedPercent) << at << ": more than " << known->second.why;
            EXPECT_LE(r.meanError, known->second.meanError) << at << ": more than " << known->second.why;
            continue;
        }
        ADD_FAILURE() << at << " in the page differs from " << against << " (" << describe(c, t)
                      << "), from the native render under WebGL 2's rules (" << describe(r, t)
                      << ") and beyond the silhouette and a hundredth of a pixel's move (" << describe(m, t)
                      << "); the images: " << keep << "-*.png";
    }
    for (const auto& [key, known] : kRendererShown)
        EXPECT_TRUE(seen.count(key)) << key << " now passes the checks: take it out of kRendererShown";
    EXPECT_GT(goldens, 20) << "most steps are compared with their golden images";
    std::printf("the page against the native program, %zu steps (%s):\n%s", steps.size(),
                context->info().renderer.c_str(), report.empty() ? "every step matches\n" : report.c_str());
}

TEST(Web, ABrokenStudentFileShowsItsCompileErrorAtItsLineInTheEditor) {
    buildSite();
    Server server;
    ASSERT_FALSE(server.url.empty());
    nlohmann::json done = server.load("test=compile-error&lab=01-filters");
    ASSERT_TRUE(done.value("ok", false)) << done.dump();
    EXPECT_EQ(done["file"], "labs/01-filters/filters.glsl");
    EXPECT_NE(std::string(done["error"]).find("filters.glsl:7"), std::string::npos) << done["error"];
    EXPECT_EQ(done["marked"], nlohmann::json::array({7})) << "the editor marks line 7, where the broken line is";
    ASSERT_FALSE(done["shown"].empty());
    EXPECT_EQ(std::string(done["shown"][0]).rfind("01-filters/filters.glsl:7: ", 0), 0u) << done["shown"][0];
}

// A student at the keyboard alone (web/tests/cdp.py sends real key events
// to chromium): Tab reaches every control in order and leaves the editor by
// Esc, Tab; Right on the canvas steps the lecture; typing and Ctrl+S in the
// editor saves and compiles; Enter on Run tests shows the results, which
// take the focus, and Esc closes them and gives it back.
TEST(Web, ThePageWorksFromTheKeyboard) {
    buildSite();
    Server server;
    ASSERT_FALSE(server.url.empty());
    test::TempDir out;
    ASSERT_EQ(test::run("timeout 300 python3 " + kRoot + "/web/tests/cdp.py keyboard " + server.url + " " + out.path +
                        " > " + out.path + "/cdp.log 2>&1"),
              0)
        << test::readFile(out.path + "/cdp.log");
    const nlohmann::json k = nlohmann::json::parse(test::readFile(out.path + "/keyboard.json"));
    ASSERT_TRUE(k["loaded"].get<bool>()) << k.dump(1);
    EXPECT_EQ(k["tab_order"], nlohmann::json::parse(R"(["lab", "run-tests", "toggle-code", "open-folder", "download",
        "canvas", "button:01-filters/filters.g", "source", "revert"])"));
    EXPECT_FALSE(k["step_keys"].empty()) << "Right on the canvas compiled no new step";
    EXPECT_TRUE(k["saved"].get<bool>());
    EXPECT_TRUE(k["compiled"].get<bool>());
    EXPECT_TRUE(k["tests_open"].get<bool>());
    EXPECT_NE(std::string(k["tests_text"]).find("function:wrapIndex"), std::string::npos) << k["tests_text"];
    EXPECT_EQ(k["focus_in_dialog"], "tests-close");
    EXPECT_TRUE(k["tests_closed"].get<bool>());
    EXPECT_EQ(k["focus_after_close"], "run-tests");
}

// A browser whose WebGL 2 cannot draw into float images (no
// EXT_color_buffer_float): the lab runs, and Run tests says why it cannot,
// and what to do, in place of results.
TEST(Web, WithoutFloatTargetsRunTestsSaysWhyInPlaceOfResults) {
    buildSite();
    Server server;
    ASSERT_FALSE(server.url.empty());
    nlohmann::json done = server.load("test=no-float&lab=01-filters");
    ASSERT_TRUE(done.value("ok", false)) << done.dump();
    const std::string text = done["text"];
    EXPECT_NE(text.find("EXT_color_buffer_float"), std::string::npos) << text;
    EXPECT_NE(text.find("./texmap grade"), std::string::npos) << text;
    EXPECT_EQ(text.find("function:"), std::string::npos) << "no results where none could be made:\n" << text;
}

// What the site holds is what a student copy holds: each file packed (its
// list is in texmap-data.js, its bytes in texmap.data) is a lab file equal
// to labs/, a visible golden, a public plan without any hidden test, the
// recorded visible cases, or the course's settings. Never a solution.
TEST(Web, TheSiteHoldsOnlyWhatAStudentCopyHolds) {
    buildSite();
    const std::string list = test::readFile(kRoot + "/build/web/texmap-data.js");
    const std::string data = test::readFile(kRoot + "/build/web/texmap.data");
    std::set<std::string> hidden;
    for (const TestPlan& plan : loadPlans(kRoot))
        for (const TestSpec& t : plan.tests)
            if (!t.isPublic()) hidden.insert(plan.lab + " " + t.id());
    ASSERT_FALSE(hidden.empty()) << "no hidden test: this check would check nothing";
    test::TempDir dir;
    int files = 0, labFiles = 0, goldens = 0;
    const std::string key = "{\"filename\": \"/texmap/";
    for (size_t at = list.find(key); at != std::string::npos; at = list.find(key, at + 1)) {
        // {"filename": "/texmap/PATH", "start": N, "end": M}
        const size_t from = at + key.size(), quote = list.find('"', from);
        const std::string path = list.substr(from, quote - from);
        const size_t start = std::stoul(list.substr(list.find("\"start\": ", quote) + 9));
        const size_t end = std::stoul(list.substr(list.find("\"end\": ", quote) + 7));
        const std::string bytes = data.substr(start, end - start);
        files++;
        EXPECT_EQ(path.find("solution"), std::string::npos) << path;
        if (path.rfind("labs/", 0) == 0) {
            EXPECT_EQ(bytes, test::readFile(kRoot + "/" + path)) << path << " is not the lab's own file";
            labFiles++;
        } else if (path.rfind("autograder/golden/", 0) == 0) {
            const fs::path p(path);
            if (p.filename() == "manifest.json") continue;
            const nlohmann::json manifest =
                nlohmann::json::parse(test::readFile(kRoot + "/" + p.parent_path().string() + "/manifest.json"));
            const nlohmann::json& image = manifest["images"][p.filename().string()];
            EXPECT_EQ(image.value("visibility", ""), "visible") << path << " is not a visible golden";
            EXPECT_EQ(bytes, test::readFile(kRoot + "/" + path)) << path;
            goldens++;
        } else if (path.rfind("autograder/plans/", 0) == 0) {
            const TestPlan plan = loadPlan(dir.file(fs::path(path).filename().string(), bytes));
            EXPECT_FALSE(plan.tests.empty()) << path;
            for (const TestSpec& t : plan.tests)
                EXPECT_FALSE(hidden.count(plan.lab + " " + t.id()) || !t.isPublic()) << path << " holds " << t.id();
        } else {
            EXPECT_TRUE(path == "autograder/course.toml" || path.rfind("autograder/cases/", 0) == 0) << path;
        }
    }
    EXPECT_GT(files, 50);
    EXPECT_GT(labFiles, 20);
    EXPECT_GT(goldens, 10);
}

// A submission for the page's function tests: every lab's files from
// solutions/, with `mistake` (if any) applied to its lab, under dir/name/labs.
nlohmann::json writeSubmission(const std::string& dir, const std::string& name, const std::vector<std::string>& labs,
                               const Lab* lab = nullptr, const SolutionChange* mistake = nullptr) {
    const fs::path labsDir = fs::path(dir) / name / "labs";
    fs::create_directories(labsDir);
    fs::copy(kRoot + "/solutions", labsDir, fs::copy_options::recursive);
    if (mistake) writeMistake(*lab, *mistake, shaderDir(*lab, true, ""), (labsDir / lab->id).string());
    nlohmann::json files = nlohmann::json::array();
    for (const auto& e : fs::recursive_directory_iterator(labsDir))
        if (e.is_regular_file()) files.push_back({{"path", fs::relative(e.path(), fs::path(dir) / name).string()}});
    return {{"name", name}, {"labs", labs}, {"files", files}};
}

// The page's Run tests button, on the solution and on two known mistakes of
// each lab: each visible function test's verdict is the native grade's.
// The page has only the visible cases, as a student copy; natively every
// case runs, so a verdict that differs is a mistake the visible cases miss.
TEST(Web, TheFunctionTestsInThePageGiveTheNativeVerdicts) {
    buildSite();
    test::TempDir subs;
    nlohmann::json list = nlohmann::json::array();
    std::vector<std::string> every;
    for (const Lab& lab : allLabs()) every.push_back(lab.id);
    list.push_back(writeSubmission(subs.path, "solution", every));
    std::vector<TestPlan> plans = loadPlans(kRoot);
    for (const TestPlan& plan : plans) {
        const Lab& lab = findLab(plan.lab);
        std::set<std::string> tested;
        for (const TestSpec& t : plan.tests)
            if (t.kind == "function" && t.isPublic()) tested.insert(t.task);
        int taken = 0;
        for (const SolutionChange& m : loadMistakes(lab))
            if (taken < 2 && tested.count(m.task))
                list.push_back(writeSubmission(subs.path, lab.id + ".m-" + m.name, {lab.id}, &lab, &m)), ++taken;
        EXPECT_EQ(taken, 2) << lab.id << " has two known mistakes that a visible function test checks";
    }
    std::ofstream(subs.path + "/submissions.json") << list.dump();
    Server server(subs.path);
    ASSERT_FALSE(server.url.empty());
    nlohmann::json done = server.load("test=functions&lab=01-filters");
    ASSERT_TRUE(done.value("ok", false)) << done.dump();
    std::string report;
    for (const nlohmann::json& sub : list)
        for (const nlohmann::json& labName : sub["labs"]) {
            const std::string name = sub["name"], lab = labName;
            const std::string pageText = test::readFile(server.results + "/" + name + "/" + lab + ".txt");
            const std::string pageJson = test::readFile(server.results + "/" + name + "/" + lab + ".json");
            ASSERT_FALSE(pageJson.empty()) << name << " " << lab << ": the page wrote no results: " << pageText;
            GradeResult page = gradeFromJson(nlohmann::json::parse(pageJson));
            // Natively as in a student copy, which has no solutions/ to
            // isolate a function test with (isolate.h: a wrong function
            // fails the tests of the functions that call it there too) and
            // no known mistakes' signatures to name one by.
            GradeOptions options;
            options.labs = {lab}, options.kind = "function", options.isolateFunctions = false;
            options.matchMistakes = GradeOptions::Matching::None;
            GradeResult native = gradeSubmission(subs.path + "/" + name + "/labs", options);
            // Per test: its verdict, its failing groups, and the level-1 hints
            // the plan gives (of a group, of the test, of a test it depends
            // on). The hints that quote outputs, and the known mistakes'
            // (whose signatures stay with the instructor), may differ.
            std::map<std::string, std::string> pageVerdicts, nativeVerdicts;
            std::map<std::string, std::set<std::string>> pageSaid, nativeSaid;
            auto said = [](const TestResult& t) {
                std::set<std::string> out;
                for (const FailingGroup& g : t.groups) out.insert("group " + g.name);
                for (const Hint& h : t.hints)
                    if (h.level == 1 && (h.kind == "group" || h.kind == "test" || h.kind == "depends"))
                        out.insert(h.kind + ": " + h.text);
                return out;
            };
            for (const TestResult& t : page.tests)
                pageVerdicts[t.id] = verdictName(t.verdict), pageSaid[t.id] = said(t);
            for (const TestResult& t : native.tests)
                if (t.visibility == "visible")
                    nativeVerdicts[t.id] = verdictName(t.verdict), nativeSaid[t.id] = said(t);
            EXPECT_EQ(pageVerdicts, nativeVerdicts) << name << " " << lab << ", the page said:\n" << pageText;
            EXPECT_EQ(pageSaid, nativeSaid) << name << " " << lab << ": the groups and hints differ";
            EXPECT_FALSE(pageVerdicts.empty()) << name << " " << lab;
            long failed = 0;
            for (const auto& [id, v] : pageVerdicts) failed += v != "pass";
            if (name == "solution")
                EXPECT_EQ(failed, 0) << lab << ":\n" << pageText;
            else
                EXPECT_GT(failed, 0) << name << ": a known mistake passes in the page:\n" << pageText;
            // As the local grade in a student copy: each test says that the
            // course's grader runs more cases, and the page says it once for all.
            std::map<std::string, long> pageCases, nativeCases;
            for (const TestResult& t : page.tests) {
                const long more = t.metrics.value("cases_not_here", 0L);
                pageCases[t.id] = t.metrics.value("cases", 0L) + more;
                EXPECT_EQ(t.summary.find("the course's grader also runs") != std::string::npos, more > 0) << t.summary;
            }
            for (const TestResult& t : native.tests)
                if (t.visibility == "visible") nativeCases[t.id] = t.metrics.value("cases", 0L);
            EXPECT_EQ(pageCases, nativeCases) << "the page's cases and those it says it has not are the native grade's";
            EXPECT_NE(pageText.find("The course's grader runs more"), std::string::npos) << pageText;
            report +=
                format("  %-40s %-12s %zu tests, %ld failed\n", name.c_str(), lab.c_str(), pageVerdicts.size(), failed);
        }
    std::printf("the page's function tests, against the native grade:\n%s", report.c_str());
}

}  // namespace
}  // namespace texmap
