// The bench's ground truth, its cost model and its report, and a whole
// `texmap bench --quick` run.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "bench/experiments.h"
#include "bench/methods.h"
#include "bench/metrics.h"
#include "bench/report.h"
#include "bench/truth.h"
#include "bench/view_measure.h"
#include "framework/renderer.h"
#include "framework/tests/test_util.h"
#include "framework/view_readout.h"

namespace texmap::bench {
namespace {

namespace fs = std::filesystem;

struct Case {
    Scene scene;
    Image texture;
    PlaneView view() const { return PlaneView(scene, 0, scene.width, scene.height, texture.width, texture.height); }
};

Case makeCase(const std::string& name, const std::string& texture, int size, const std::string& edit = "",
              const std::string& by = "") {
    std::string toml = sceneToml(name, texture, size);
    if (!edit.empty()) toml.replace(toml.find(edit), edit.size(), by);
    Case c{parseScene(toml, projectRoot() + "/bench/" + name + ".toml"), {}};
    c.texture = loadTextureImage(c.scene, *c.scene.texture("tex1"));
    return c;
}

double largestFromHalf(const Picture& p, long* counted = nullptr) {
    double most = 0;
    long n = 0;
    for (size_t i = 0; i < p.rgb.size(); ++i)
        if (p.covered[i]) most = std::max(most, std::abs(p.rgb[i].x - 0.5)), ++n;
    if (counted) *counted = n;
    return most;
}

// Every scene and texture the page reports: N and 2N agree within the
// stated tolerance.
TEST(Truth, ConvergesOnEveryCaseWithinTheStatedTolerance) {
    for (const std::string& name : sceneNames())
        for (const char* texture : {"checker", "photo", "sinusoid"}) {
            Case c = makeCase(name, texture, 64);
            Truth t = groundTruth(c.view(), c.texture);
            EXPECT_TRUE(t.accepted()) << name << " " << texture << ": N against 2N " << t.convergence;
        }
}

// The estimate converges as N grows: each doubling brings it closer to the
// finest one.
TEST(Truth, FixedSampleCountsConvergeAsTheyDouble) {
    Case c = makeCase("floor-10", "checker", 48);
    PlaneView view = c.view();
    Picture finest = boxIntegral(view, c.texture, 64);
    double last = 1e9;
    for (int n : {2, 4, 8, 16}) {
        Picture p = boxIntegral(view, c.texture, n);
        double sum = 0;
        long count = 0;
        for (size_t i = 0; i < p.rgb.size(); ++i)
            if (p.covered[i]) sum += glm::dot(p.rgb[i] - finest.rgb[i], p.rgb[i] - finest.rgb[i]), count += 3;
        double rmse = std::sqrt(sum / double(count));
        EXPECT_LT(rmse, last) << "n = " << n;
        last = rmse;
    }
    EXPECT_LT(last, 0.01);
}

// At exactly 8 texels a pixel across s the sinusoid's box average is 1/2;
// at 2 (a quarter period) it is not, so the check can fail.
TEST(Truth, ReproducesTheSinusoidsAnalyticBoxAverage) {
    Case whole = makeCase("one-axis", "sinusoid", 256, "height = 256", "height = 16");
    Truth t = groundTruth(whole.view(), whole.texture);
    long counted = 0;
    EXPECT_LT(largestFromHalf(t.picture, &counted), kTruthTolerance);
    EXPECT_GT(counted, 250 * 14);
    Case half = makeCase("one-axis", "sinusoid", 256, "uv_scale = [8, 1]", "uv_scale = [2, 1]");
    EXPECT_GT(largestFromHalf(groundTruth(half.view(), half.texture).picture), 0.2);
}

// Where no filter can differ (magnified, bilinear, the texel-cell edges
// aside), the hardware's LINEAR agrees with the truth: the mapping, the
// rows' order and the texel centres are the GPU's.
TEST(Truth, AgreesWithTheHardwaresBilinearUnderMagnification) {
    auto context = test::contextOrSkip(Backend::Auto);
    Case c = makeCase("closeup", "photo", 96);
    const Lab& lab = findLab("01-filters");
    ProgramCache programs(lab.programFiles(test::referenceShaders(lab)));
    Method linear;
    linear.sampler.minFilter = linear.sampler.magFilter = GL_LINEAR;
    MethodRunner runner(c.scene, lab, programs);
    Image hardware = runner.render(linear);
    Truth t = groundTruth(c.view(), c.texture);
    EXPECT_LT(errors(t.picture, hardware).rmse, 1.0 / 255);
    // Turned upside down it would be far off: the check can fail.
    c.scene.objects[0].texMatrix = glm::mat3(1, 0, 0, 0, -1, 0, 0, 1, 1) * c.scene.objects[0].texMatrix;
    EXPECT_GT(errors(groundTruth(c.view(), c.texture).picture, hardware).rmse, 10.0 / 255);
}

// The cost model: GL's rules for how many texels each filter reads.
TEST(Fetches, FollowGLsRulesPerFilter) {
    Case minified = makeCase("one-axis", "checker", 32);   // lambda = log2(64): minified
    Case magnified = makeCase("closeup", "checker", 256);  // 8 pixels a texel: lambda < 0
    auto fetches = [](const Case& c, GLenum min, GLenum mag, float aniso = 1) {
        Method m;
        m.sampler.minFilter = min, m.sampler.magFilter = mag, m.sampler.anisotropy = aniso;
        return fetchesPerPixel(m, c.view(), c.texture.width, c.texture.height);
    };
    EXPECT_DOUBLE_EQ(fetches(minified, GL_NEAREST, GL_NEAREST), 1);
    EXPECT_DOUBLE_EQ(fetches(minified, GL_LINEAR, GL_LINEAR), 4);
    EXPECT_DOUBLE_EQ(fetches(minified, GL_NEAREST_MIPMAP_LINEAR, GL_NEAREST), 2);
    EXPECT_DOUBLE_EQ(fetches(minified, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR), 8);
    EXPECT_DOUBLE_EQ(fetches(magnified, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR), 4);  // the mag filter
    // 64 texels across s, 8 down t a pixel: 8 probes of the anisotropic footprint at most.
    EXPECT_DOUBLE_EQ(fetches(minified, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 16), 8 * 8);
    EXPECT_DOUBLE_EQ(fetches(minified, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 4), 4 * 8);
    // Between lambda 0 and 0.5 the spec keeps LINEAR magnification for the
    // NEAREST_MIPMAP_* filters (c = 0.5); with NEAREST magnification c is 0.
    Case slightly = makeCase("closeup", "checker", 256, "uv_scale = [0.125, 0.125]", "uv_scale = [1.19, 1.19]");
    EXPECT_DOUBLE_EQ(fetches(slightly, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR), 4);
    EXPECT_DOUBLE_EQ(fetches(slightly, GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST), 1);
    // Past the last level (512 texels a pixel, q = 8) one level is read, not two.
    Case past = makeCase("one-axis", "checker", 8, "uv_scale = [8, 1]", "uv_scale = [16, 1]");
    EXPECT_DOUBLE_EQ(fetches(past, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR), 4);
    EXPECT_DOUBLE_EQ(fetches(past, GL_NEAREST_MIPMAP_LINEAR, GL_NEAREST), 1);
    Method ss;
    ss.supersample = 2;
    EXPECT_DOUBLE_EQ(fetchesPerPixel(ss, minified.view(), 256, 256), 4 * 8);
}

// A method is on the front unless another is no slower and better by more
// than the truth's tolerance; closer than that they are one error.
TEST(Report, ThePageCallsNoDifferenceSmallerThanTheTruthsTolerance) {
    auto row = [](const std::string& m, double rmse, double ms) {
        Row r;
        r.experiment = "filters", r.scene = "s", r.texture = "t", r.method = m, r.path = "hardware";
        r.size = 8, r.rmse = rmse, r.ms = ms;
        return r;
    };
    std::vector<Row> rows = {row("fast", 0.100, 1), row("tie", 0.100 - kTruthTolerance / 2, 2),
                             row("better", 0.100 - 3 * kTruthTolerance, 3), row("worse", 0.2, 4)};
    markPareto(rows);
    EXPECT_TRUE(rows[0].pareto);
    EXPECT_FALSE(rows[1].pareto) << "slower and no better beyond the tolerance";
    EXPECT_TRUE(rows[2].pareto);
    EXPECT_FALSE(rows[3].pareto);
    Results res;
    res.rows = rows;
    std::string md = summaryMarkdown(res, {});
    EXPECT_NE(md.find("| 1 | better |"), std::string::npos) << md;
    EXPECT_NE(md.find("| 2 | tie |"), std::string::npos) << md;
    EXPECT_NE(md.find("| =2 | fast |"), std::string::npos) << md;
    std::vector<Row> back = parseRowsCsv(rowsCsv(rows));
    ASSERT_EQ(back.size(), rows.size());
    for (size_t i = 0; i < rows.size(); ++i) {
        EXPECT_EQ(back[i].method, rows[i].method);
        EXPECT_NEAR(back[i].rmse, rows[i].rmse, 1e-6);
        EXPECT_NEAR(back[i].ms, rows[i].ms, 1e-3);
        EXPECT_EQ(back[i].pareto, rows[i].pareto);
    }
    // A line that is not what rowsCsv writes is an error naming its line.
    std::string bad = rowsCsv(rows);
    bad.replace(bad.find(",0.1,"), 5, ",x.1,");
    try {
        parseRowsCsv(bad, "filters.csv");
        ADD_FAILURE() << "a field that is no number was read";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("filters.csv:2"), std::string::npos) << e.what();
    }
}

// `texmap bench --quick` as the suite runs it: every method on every case,
// well-formed CSV with no NaN, the plots drawn.
TEST(Bench, QuickRunWritesCsvSummaryAndPlotsForEveryMethod) {
    // Without gnuplot (a build made with TEXMAP_SKIP_INSTALL=1) all but the plots.
    const bool plots = std::system("command -v gnuplot > /dev/null 2>&1") == 0;
    test::TempDir dir;
    std::string command = std::string(TEXMAP_BINARY) + " bench --quick --out " + dir.path + "/out" +
                          (plots ? "" : " --no-plots") + " > " + dir.path + "/log 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << std::ifstream(dir.path + "/log").rdbuf();
    auto read = [&](const std::string& f) {
        std::stringstream s;
        s << std::ifstream(dir.path + "/out/" + f).rdbuf();
        return s.str();
    };
    std::vector<Row> filters = parseRowsCsv(read("filters.csv"));
    std::vector<Row> growth = parseRowsCsv(read("growth.csv"));
    std::vector<Row> backends = parseRowsCsv(read("backends.csv"));
    ASSERT_FALSE(filters.empty());
    EXPECT_FALSE(growth.empty());
    EXPECT_FALSE(backends.empty());
    std::set<std::string> cases, methods;
    for (const Row& r : filters) cases.insert(r.scene + " " + r.texture), methods.insert(r.method + " " + r.path);
    EXPECT_EQ(cases.size(), 6u);
    std::set<std::string> expected;
    for (const Method& m : filterMethods(true)) expected.insert(m.name + " " + pathName(m.path));
    // Anisotropic filtering only where the driver has the extension.
    for (const std::string& m : expected) EXPECT_TRUE(m.rfind("aniso", 0) == 0 || methods.count(m)) << m;
    EXPECT_EQ(filters.size(), cases.size() * methods.size());
    for (const std::vector<Row>* rows : {&filters, &growth, &backends})
        for (const Row& r : *rows) {
            for (double v : {r.rmse, r.largest, r.flicker, r.contrast, r.ssim, r.fetches, r.ms, r.gpuMs})
                EXPECT_TRUE(std::isfinite(v)) << r.scene << " " << r.method;
            EXPECT_EQ(r.nonFinite, 0) << r.scene << " " << r.method;
            EXPECT_GT(r.ms, 0);
            EXPECT_GE(r.fetches, 1);
        }
    std::string summary = read("summary.md");
    EXPECT_NE(summary.find("every truth is accepted"), std::string::npos);
    if (plots) {
        int svgs = 0;
        for (const auto& e : fs::directory_iterator(dir.path + "/out/plots"))
            if (e.path().extension() == ".svg") {
                std::string svg = read("plots/" + e.path().filename().string());
                EXPECT_NE(svg.find("<svg"), std::string::npos) << e.path();
                ++svgs;
            }
        // One a case, growth, lab 4's bounces and methods, lab 3's parallax, labs 3 and 4's growth.
        EXPECT_EQ(svgs, int(cases.size()) + 5);
    }
    // Labs 3 and 4: every step, each bounce count, cube size, Fresnel and dispersion method, size; no NaN.
    std::string shading = read("shading.csv");
    std::istringstream lines(shading);
    std::string line;
    std::getline(lines, line);
    std::map<std::string, int> rowsOf;
    while (std::getline(lines, line)) {
        rowsOf[line.substr(0, line.find(','))]++;
        EXPECT_EQ(line.find("nan"), std::string::npos) << line;
        EXPECT_EQ(line.find("inf"), std::string::npos) << line;
    }
    EXPECT_EQ(rowsOf["steps"], findLab("03-mirror").lastStep() + findLab("04-diamond").lastStep());
    EXPECT_EQ(rowsOf["bounces"], 9);
    EXPECT_EQ(rowsOf["parallax"], 10);  // five cube sizes, steps 7 and 8
    EXPECT_EQ(rowsOf["fresnel-schlick"], 2);
    EXPECT_EQ(rowsOf["fresnel-exact"], 2);
    EXPECT_EQ(rowsOf["dispersion-off"], 1);
    EXPECT_EQ(rowsOf["dispersion-on"], 1);
    EXPECT_EQ(rowsOf["growth"], 4);
}

// The lab 1 window's readout: what is on screen against the truth, and a
// clear "not for" where the truth does not apply.
TEST(WindowReadout, MeasuresTheViewShownAndSaysWhenItCannot) {
    auto context = test::contextOrSkip(Backend::Auto);
    const Lab& lab = findLab("01-filters");
    ProgramCache programs(lab.programFiles(test::referenceShaders(lab)));
    ViewShown v{loadScene(lab.scenePath("plane")), 1, {}, {}};
    v.picture = renderScene(v.scene, lab, programs, 1);
    std::string line = measureLab1View(v);
    EXPECT_NE(line.find("RMSE"), std::string::npos) << line;
    // The nearest filter on the same view is further from the truth.
    ViewShown nearest = v;
    nearest.scene.textures[0].sampler.minFilter = nearest.scene.textures[0].sampler.magFilter = GL_NEAREST;
    nearest.picture = renderScene(nearest.scene, lab, programs, 1);
    auto rmseOf = [](const std::string& s) { return std::stod(s.substr(s.find("RMSE ") + 5)); };
    EXPECT_GT(rmseOf(measureLab1View(nearest)), rmseOf(line) + 1);
    v.step = 6;
    EXPECT_NE(measureLab1View(v).find("not for a step that shows two pictures"), std::string::npos);
    ViewShown clamped = nearest;
    clamped.step = 1;
    clamped.scene.textures[0].sampler.wrapS = GL_CLAMP_TO_EDGE;
    EXPECT_NE(measureLab1View(clamped).find("the truth repeats"), std::string::npos) << measureLab1View(clamped);
}

// The window's side: a measure starts once the view has been still a
// moment, its answer shows for that view only, and a change measures again.
TEST(WindowReadout, AnswersForTheViewItMeasuredOnly) {
    setViewMeasure("test-lab", [](const ViewShown& v) { return "step " + std::to_string(v.step); });
    ViewReadout readout("test-lab");
    ASSERT_TRUE(readout.active());
    EXPECT_FALSE(ViewReadout("no-such-lab").active());
    int step = 3;
    auto capture = [&] {
        ViewShown v;
        v.step = step;
        return v;
    };
    auto waitFor = [&](const std::string& key) {
        for (int i = 0; i < 400; ++i) {
            if (readout.update(key, capture)) return true;
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        return false;
    };
    ASSERT_TRUE(waitFor("a"));
    EXPECT_EQ(readout.text(), "step 3");
    step = 4;
    readout.update("b", capture);
    EXPECT_NE(readout.text().find("the view changed"), std::string::npos) << readout.text();
    ASSERT_TRUE(waitFor("b"));
    EXPECT_EQ(readout.text(), "step 4");
}

}  // namespace
}  // namespace texmap::bench
