// What a submission may do: not compile, loop forever, crash the driver,
// leave files out, or hand in links, huge files and binary junk. Each costs
// the affected tests only, with a message that says why.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "autograder/grader.h"
#include "autograder/plan.h"
#include "autograder/tests/grader_test_util.h"
#include "framework/error.h"

namespace texmap {
namespace {

namespace fs = std::filesystem;

std::vector<const TestResult*> ofLab(const GradeResult& r, const std::string& lab) {
    std::vector<const TestResult*> out;
    for (const auto& t : r.tests)
        if (t.lab == lab) out.push_back(&t);
    return out;
}

TEST(Robustness, CompileErrorScoresThatLabZeroWithFileAndLineAndOthersStillGrade) {
    test::TempDir sub;
    test::plantLab(sub.path, "01-filters", true, [](std::string& text) {
        size_t at = text.find("return clamp(i, 0, size - 1);");
        ASSERT_NE(at, std::string::npos);
        text.replace(at, 29, "return clamp(i, 0, sizee - 1);");
    });
    test::plantLab(sub.path, "02-faces", true);
    std::string text = test::readFile(sub.path + "/01-filters/filters.glsl");
    size_t line = 1 + size_t(std::count(text.begin(), text.begin() + long(text.find("sizee")), '\n'));
    // One worker per lab (grade-all), and a lab's image and function tests side by side (texmap grade).
    for (int atOnce : {1, 2}) {
        GradeOptions options;
        options.labsAtOnce = atOnce;
        GradeResult r = gradeSubmission(sub.path, options);
        std::vector<const TestResult*> lab1 = ofLab(r, "01-filters");
        ASSERT_FALSE(lab1.empty());
        // Once, with the file and line, on the lab's first test; the others point there.
        EXPECT_NE(test::said(*lab1[0]).find("01-filters/filters.glsl:" + std::to_string(line) + ":"), std::string::npos)
            << test::said(*lab1[0]);
        for (const TestResult* t : lab1) {
            EXPECT_EQ(t->verdict, Verdict::CompileError) << t->id;
            EXPECT_EQ(t->score, 0);
            if (t != lab1[0]) {
                EXPECT_EQ(test::said(*t),
                          "the lab's files do not compile: the compiler's message is under " + lab1[0]->id);
            }
            EXPECT_EQ(test::said(*t).find("texmap-submission"), std::string::npos)
                << "the private copy's path leaked: " << test::said(*t);
        }
        for (const TestResult* t : ofLab(r, "02-faces"))
            EXPECT_EQ(t->verdict, Verdict::Pass) << t->id << test::said(*t);
    }
}

// A function whose signature the student changed, consistently in their own
// file: only the tests that call it fail to compile, whichever way the lab's
// tests are split among workers.
TEST(Robustness, AChangedSignatureCostsOnlyTheTestsThatCallIt) {
    test::TempDir sub;
    // lookupFace is the lab's first function and step 1's, so its programs are
    // the first each worker compiles.
    test::plantLab(sub.path, "02-faces", true, [](std::string& text) {
        size_t at = text.find("vec4 lookupFace(");
        ASSERT_NE(at, std::string::npos);
        text.replace(at, 4, "vec3");
        at = text.find("return texture(t, texCoords);", at);
        ASSERT_NE(at, std::string::npos);
        text.replace(at, 29, "return texture(t, texCoords).rgb;");
    });
    for (int atOnce : {1, 2}) {
        GradeOptions options;
        options.labs = {"02-faces"};
        options.labsAtOnce = atOnce;
        GradeResult r = gradeSubmission(sub.path, options);
        TestPlan plan = loadPlan(planPath(TEXMAP_SOURCE_DIR, "02-faces"));
        ASSERT_EQ(r.tests.size(), plan.tests.size());
        int failing = 0;
        for (size_t i = 0; i < r.tests.size(); ++i) {
            const TestSpec& spec = plan.tests[i];
            bool calls = spec.task == "L2.1" || std::count(spec.uses.begin(), spec.uses.end(), "L2.1");
            failing += calls;
            EXPECT_EQ(r.tests[i].verdict, calls ? Verdict::CompileError : Verdict::Pass)
                << "labs at once " << atOnce << ": " << r.tests[i].id << ": " << test::said(r.tests[i]);
        }
        EXPECT_GE(failing, 2) << "the function test and an image of step 1";
        EXPECT_LT(failing, int(r.tests.size()) - 2);
    }
}

const char* kThreeTests = R"(lab = "01-filters"
[[function]]
name = "wrapIndex"
time_limit = 3
[[image]]
scene = "closeup"
time_limit = 3
[[function]]
name = "levelOfDetail"
time_limit = 3
)";

TEST(Robustness, AnEndlessLoopTimesOutThatTestAndTheOtherTestsStillRun) {
    test::PrivateRoot root("01-filters", kThreeTests);
    test::TempDir sub;
    // llvmpipe counts the rounds of all of a shader's loops together and ends
    // them at 65535, so a shader cannot hang it for ever; 65535 rounds of 64
    // dependent sines per pixel in bilinear, which only closeup uses, run for
    // minutes, as an endless loop would on a GPU. One loop with a long body:
    // 64 loops of one sine each share those rounds, and took minutes only with
    // LLVM's optimisations on (2.6 s with the quick code generator the grader
    // uses), so that time was the optimiser's.
    test::plantLab(sub.path, "01-filters", true, [](std::string& text) {
        size_t at = text.find("vec4 sampleBilinear(");
        ASSERT_NE(at, std::string::npos);
        text.insert(at,
                    "#define SIN4 a = sin(a + s); a = sin(a * 1.5); a = sin(a + 0.25); a = sin(a - s);\n"
                    "#define SIN16 SIN4 SIN4 SIN4 SIN4\n"
                    "float spin(float s) {\n    float a = s;\n"
                    "    for (int k = 0; k < 65535; ++k) {\n        SIN16 SIN16 SIN16 SIN16\n    }\n"
                    "    return a;\n}\n");
        at = text.find("    ivec2 size = levelSize(t, level);\n    vec2 a = uv");
        ASSERT_NE(at, std::string::npos);
        text.insert(at, "    uv.x += spin(uv.y) * 1e-30;\n");
    });
    GradeResult r = gradeSubmission(sub.path, GradeOptions{});
    ASSERT_EQ(r.tests.size(), 3u);
    EXPECT_EQ(test::byId(r, "function:wrapIndex").verdict, Verdict::Pass);
    const TestResult& loop = test::byId(r, "image:closeup");
    EXPECT_EQ(loop.verdict, Verdict::Timeout) << test::said(loop);
    EXPECT_NE(test::said(loop).find("processor time"), std::string::npos) << test::said(loop);
    EXPECT_EQ(test::byId(r, "function:levelOfDetail").verdict, Verdict::Pass);
    EXPECT_LT(r.seconds, 30) << "the timeout must cut the loop short";
}

TEST(Robustness, ARendererThatCrashesCostsOnlyItsTests) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "ASan builds run workers without an address-space cap";
#endif
    // With its address space capped at 400 MiB, llvmpipe dies (SIGSEGV) as
    // it sets up: a driver crash on demand, the same on every machine here.
    test::PrivateRoot root("01-filters", kThreeTests);
    test::TempDir sub;
    test::plantLab(sub.path, "01-filters", true);
    GradeOptions o;
    o.memoryLimitMiB = 400;
    GradeResult r = gradeSubmission(sub.path, o);
    ASSERT_EQ(r.tests.size(), 3u);
    for (const auto& t : r.tests) {
        EXPECT_EQ(t.verdict, Verdict::Crash) << t.id << ": " << test::said(t);
        EXPECT_EQ(t.score, 0);
        EXPECT_FALSE(test::said(t).empty());
    }
    // The grader itself is fine, and so is the staging copy it grades from.
    o.memoryLimitMiB = 4096;
    EXPECT_EQ(gradeSubmission(sub.path, o).score(), 3);
}

TEST(Robustness, MissingFilesCostOnlyTheirLab) {
    test::TempDir sub;
    test::plantLab(sub.path, "02-faces", true);
    GradeResult r = gradeSubmission(sub.path, GradeOptions{});
    for (const TestResult* t : ofLab(r, "01-filters")) {
        EXPECT_EQ(t->verdict, Verdict::Missing);
        EXPECT_NE(test::said(*t).find("filters.glsl"), std::string::npos);
    }
    for (const TestResult* t : ofLab(r, "02-faces")) EXPECT_EQ(t->verdict, Verdict::Pass);
}

TEST(Robustness, LinksHugeFilesAndBinaryJunkAreRefusedAndExtrasListed) {
    std::string solutions = std::string(TEXMAP_SOURCE_DIR) + "/solutions";
    auto refused = [&](const std::function<void(const std::string&)>& make, const std::string& says) {
        test::TempDir sub;
        fs::create_directories(sub.path + "/01-filters");
        make(sub.path + "/01-filters/filters.glsl");
        test::plantLab(sub.path, "02-faces", false);
        sub.file("notes.txt", "extra");
        sub.file("build/huge.bin", std::string(1 << 20, 'x'));
        GradeResult r = gradeSubmission(sub.path, GradeOptions{});
        bool noted = false;
        for (const auto& n : r.notes) noted |= n.find(says) != std::string::npos;
        EXPECT_TRUE(noted) << says;
        // Refused is not missing: every test of the lab says which file and why.
        for (const TestResult* t : ofLab(r, "01-filters")) {
            EXPECT_EQ(t->verdict, Verdict::Refused) << test::said(*t);
            EXPECT_NE(test::said(*t).find("01-filters/filters.glsl"), std::string::npos) << test::said(*t);
            EXPECT_NE(test::said(*t).find(says), std::string::npos) << test::said(*t);
        }
        // The window and `render` refuse the same file, naming it.
        const Lab& lab = findLab("01-filters");
        try {
            checkStudentFiles(lab, sub.path + "/01-filters");
            ADD_FAILURE() << "render would run a file the grader refuses: " << says;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
        }
        EXPECT_NE(std::find(r.ignored.begin(), r.ignored.end(), "notes.txt"), r.ignored.end());
        EXPECT_NE(std::find(r.ignored.begin(), r.ignored.end(), "build/huge.bin"), r.ignored.end());
    };
    refused([&](const std::string& p) { fs::create_symlink(solutions + "/01-filters/filters.glsl", p); },
            "symbolic link");
    refused([](const std::string& p) { std::ofstream(p) << std::string(300 * 1024, ' '); }, "over the limit");
    refused(
        [](const std::string& p) {
            std::ofstream(p, std::ios::binary) << std::string(
                "\x7f"
                "ELF\0\0\1",
                7);
        },
        "binary");
    // A linked folder is not followed either.
    test::TempDir sub;
    fs::create_directory_symlink(solutions + "/01-filters", sub.path + "/01-filters");
    GradeResult r = gradeSubmission(sub.path, GradeOptions{});
    for (const TestResult* t : ofLab(r, "01-filters")) {
        EXPECT_EQ(t->verdict, Verdict::Refused) << test::said(*t);
        EXPECT_NE(test::said(*t).find("symbolically linked folder"), std::string::npos) << test::said(*t);
    }
}

TEST(Robustness, FilesAtTheTopOrUnderLabsAreFound) {
    test::TempDir flat;
    fs::copy_file(std::string(TEXMAP_SOURCE_DIR) + "/solutions/01-filters/filters.glsl", flat.path + "/filters.glsl");
    GradeOptions o;
    o.labs = {"01-filters"};
    GradeResult r = gradeSubmission(flat.path, o);
    EXPECT_EQ(r.score(), r.maxScore());
    test::TempDir nested;
    test::plantLab(nested.path + "/labs", "01-filters", true);
    EXPECT_EQ(gradeSubmission(nested.path, o).score(), r.maxScore());
}

}  // namespace
}  // namespace texmap
