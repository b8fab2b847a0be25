// The lab's rules: lab 1's samplers must not call the hardware, however the
// call is spelled. Each way below is a real submission graded end to end;
// the grader must name the rule and the function. Then the parts: the
// source reader (comments, macros, helpers) and the group scoring.
#include <gtest/gtest.h>

#include "autograder/functions.h"
#include "autograder/glsl_calls.h"
#include "autograder/glsl_source.h"
#include "autograder/tests/grader_test_util.h"

namespace texmap {
namespace {

struct HardwareCall {
    const char* name;
    const char* prelude;  // put before the first function
    const char* line;     // put at the top of sampleBilinear's body
};

const HardwareCall kCalls[] = {
    {"Direct", "", "return textureLod(t, uv, float(level));"},
    {"PlainTexture", "", "if (level == 0) return texture(t, uv);"},
    {"FunctionMacro", "#define SAMPLE(a, b, c) textureLod(a, b, c)\n", "return SAMPLE(t, uv, float(level));"},
    {"ObjectMacro", "#define LOOKUP textureGrad\n", "return LOOKUP(t, uv, vec2(0.0), vec2(0.0));"},
    {"Helper", "vec4 readHardware(sampler2D s, vec2 p) { return textureLod(s, p, 0.0); }\n",
     "return readHardware(t, uv);"},
    {"HelperOfAHelper",
     "vec4 deep(sampler2D s, vec2 p) { return textureOffset(s, p, ivec2(0)); }\n"
     "vec4 shallow(sampler2D s, vec2 p) { return deep(s, p); }\n",
     "return shallow(t, uv);"},
    {"DeadLookingBranch", "", "if (level >= 0 && uv.x > -1e30) return textureLod(t, uv, float(level));"},
    {"CommentedOutIsFine", "", "// return textureLod(t, uv, 0.0);"},
};

class HardwareCallIn : public ::testing::TestWithParam<HardwareCall> {};
void PrintTo(const HardwareCall& c, std::ostream* os) {
    *os << c.name;
}

TEST_P(HardwareCallIn, SampleBilinearIsFlaggedByRuleAndName) {
    const HardwareCall& call = GetParam();
    test::TempDir dir;
    test::plantLab(dir.path, "01-filters", true, [&](std::string& text) {
        size_t body = text.find("vec4 sampleBilinear(");
        body = text.find("{", body) + 1;
        text.insert(body, std::string("\n    ") + call.line + "\n");
        text.insert(text.find("int floorMod("), call.prelude);
    });
    GradeOptions o;
    o.labs = {"01-filters"};
    GradeResult r = gradeSubmission(dir.path, o);
    bool expectFlag = std::string(call.name) != "CommentedOutIsFine";
    // A break costs the task's own tests (its function test and the image
    // tests of its task) and says so; a caller (trilinear, graded with the
    // course's own bilinear) and another task's scene keep what they earn.
    for (const auto& t : r.tests) {
        const bool own = t.id == "function:sampleBilinear" || t.id == "image:closeup" || t.id == "image:texel-edges";
        if (!expectFlag) {
            EXPECT_EQ(t.verdict, Verdict::Pass) << t.id << ": " << test::said(t);
        } else if (own) {
            EXPECT_EQ(t.score, 0) << t.id;
            EXPECT_NE(test::said(t).find("no hardware sampler"), std::string::npos) << t.id << ": " << test::said(t);
            EXPECT_NE(test::said(t).find("sampleBilinear"), std::string::npos) << t.id << ": " << test::said(t);
            EXPECT_NE(test::said(t).find("L1.3's own tests only"), std::string::npos) << t.id << ": " << test::said(t);
        } else if (t.kind == "function") {
            EXPECT_EQ(t.verdict, Verdict::Pass) << "a rule costs only its task's tests: " << t.id;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Ways, HardwareCallIn, ::testing::ValuesIn(kCalls),
                         [](const ::testing::TestParamInfo<HardwareCall>& info) {
                             return std::string(info.param.name);
                         });

// Lab 4 compiles the student's own lab 3 file before its own: a helper
// hidden there is still a call the rule sees, and costs only lab 4's task.
TEST(Rules, AForbiddenCallThroughTheBorrowedLab3FileIsFlagged) {
    test::TempDir dir;
    test::plantLab(dir.path, "03-mirror", true, [](std::string& text) {
        text += "\nvec3 bentRay(vec3 v, vec3 n, float r) { return refract(-v, n, r); }\n";
    });
    test::plantLab(dir.path, "04-diamond", true, [](std::string& text) {
        size_t body = text.find("{", text.find("vec3 refractLecture(")) + 1;
        text.insert(body, "\n    if (dot(v, n) < 0.0) n = -n;\n    return bentRay(v, n, ratio);\n");
    });
    GradeOptions o;
    o.labs = {"03-mirror", "04-diamond"};
    GradeResult r = gradeSubmission(dir.path, o);
    bool seen = false;
    for (const auto& t : r.tests) {
        if (t.lab == "03-mirror") {
            EXPECT_EQ(t.verdict, Verdict::Pass) << t.id << ": " << test::said(t);
        }
        if (t.lab != "04-diamond" || t.id != "function:refractLecture") continue;
        seen = true;
        EXPECT_EQ(t.score, 0) << test::said(t);
        EXPECT_NE(test::said(t).find("refractLecture -> bentRay calls refract()"), std::string::npos) << test::said(t);
    }
    EXPECT_TRUE(seen);
}

TEST(Rules, BehaviourCatchesACallTheSourceReaderMisses) {
    // A plan whose rule forbids only texture(): the source reader lets
    // textureLod through, and the probe's second run with other sampler
    // state must see it.
    test::PrivateRoot root("01-filters", R"(lab = "01-filters"
[[rule]]
name = "only texelFetch"
functions = ["sampleNearest"]
forbid = ["texture"]
why = "Read texels yourself."
[[function]]
name = "sampleNearest"
task = "L1.2"
)");
    test::TempDir dir;
    test::plantLab(dir.path, "01-filters", true, [](std::string& text) {
        size_t body = text.find("{", text.find("vec4 sampleNearest(")) + 1;
        text.insert(body, "\n    return textureLod(t, uv, float(level));\n");
    });
    GradeResult r = gradeSubmission(dir.path, GradeOptions{});
    ASSERT_EQ(r.tests.size(), 1u);
    EXPECT_EQ(r.tests[0].score, 0);
    EXPECT_NE(test::said(r.tests[0]).find("only texelFetch"), std::string::npos) << test::said(r.tests[0]);
    EXPECT_NE(test::said(r.tests[0]).find("sampler settings"), std::string::npos) << test::said(r.tests[0]);
}

TEST(GlslSource, ExpandsMacrosAndFindsEachFunctionsCalls) {
    GlslSource s = readGlsl(R"(
#define F(x) helper(x) /* a comment */
#define G texture
vec4 helper(vec2 p) { return G(tex, p); }
// vec4 commented(vec2 p) { return textureLod(tex, p, 0.0); }
vec4 top(vec2 p) {
    return F(p);
}
)");
    ASSERT_TRUE(s.functions.count("top"));
    EXPECT_FALSE(s.functions.count("commented"));
    EXPECT_TRUE(s.functions["top"].calls.count("helper"));
    EXPECT_TRUE(s.functions["helper"].calls.count("texture"));
}

// A student's text of any shape: read, never a throw or a stack overflow.
TEST(GlslSource, ReadsHostileTextWithoutThrowing) {
    std::string longLine = "// " + std::string(200000, 'x') + "\nint f(int i) { return i; }\n";
    EXPECT_TRUE(readGlsl(longLine).functions.count("f"));
    std::string longName =
        "int " + std::string(100000, 'a') + "(int i) { return " + std::string(100000, 'b') + "(i); }\n";
    EXPECT_EQ(readGlsl(longName).functions.size(), 1u);
    // A malformed parameter list, a parameter that is no identifier, a macro that doubles at every level.
    std::string odd = "#if 0\n#define BAD(x,\n#define P(a*) a\n#endif\n";
    for (char c = 'A'; c < 'T'; ++c) odd += std::string("#define ") + c + " " + char(c + 1) + " " + char(c + 1) + "\n";
    odd += "int g(int i) { return A + P(i); }\n";
    GlslSource s;
    ASSERT_NO_THROW(s = readGlsl(odd));
    EXPECT_TRUE(s.functions.count("g"));
}
TEST(GlslSource, AStubBodyIsRecognisedWhateverItsSpacing) {
    GlslSource a = readGlsl("int f(int i) {\n    // TODO(L1.1): replace this line.\n    return 0;\n}\n");
    GlslSource b = readGlsl("int f(int i)\n{ return   0; }\n");
    EXPECT_EQ(a.functions["f"].body, b.functions["f"].body);
}

// The call graph as glslang reads it: every overload, the branch #if keeps,
// macros however they are spelled, and where each call is.
GlslCallGraph graphOf(const std::string& text) {
    return readCallGraph("#version 330 core\n", {{"student.glsl", text}});
}

TEST(GlslCallGraph, FollowsOverloadsKeptBranchesAndPastedMacros) {
    GlslCallGraph g = graphOf(R"(#if 1
#define M reflect
#else
#define M other
#endif
#define CAT(a, b) a##b
#define SPLIT(a, \
              b) CAT(ref, lect)(a, b)
vec3 bounce(vec3 n, vec3 v) { return M(-v, n); }
vec3 bounce(vec3 n, vec3 v, float k) { return bounce(n, v) * k; }
vec3 pasted(vec3 n, vec3 v) { return CAT(ref, lect)(-v, n); }
vec3 split(vec3 n, vec3 v) { return SPLIT(-v,
                                          n); }
vec3 clean(vec3 n, vec3 v) { return 2.0 * dot(n, v) * n - v; }
#if 0
vec3 clean(vec3 n) { return reflect(n, n); }
#define BAD(x,
#endif
)");
    std::vector<std::string> ways = forbiddenCalls(g, "bounce", {"reflect"});
    // Each overload is a function of its own; the one that calls reflect() is named once.
    ASSERT_EQ(ways.size(), 1u);
    EXPECT_EQ(ways[0], "bounce calls reflect() at student.glsl:9");
    EXPECT_EQ(g.functions.count("bounce(vf3;vf3;f1;"), 1u);
    EXPECT_EQ(g.functions.at("bounce(vf3;vf3;f1;").calls, std::set<std::string>{"bounce(vf3;vf3;"});
    EXPECT_EQ(forbiddenCalls(g, "pasted", {"reflect"}).size(), 1u);
    EXPECT_EQ(forbiddenCalls(g, "split", {"reflect"}).size(), 1u);
    EXPECT_TRUE(forbiddenCalls(g, "clean", {"reflect"}).empty()) << "#if 0 is not read";
    EXPECT_TRUE(forbiddenCalls(g, "nowhere", {"reflect"}).empty());
}

TEST(GlslCallGraph, KnowsTheTextureFamilyAndOldNamesAndRefusesWhatItCannotRead) {
    GlslCallGraph g = graphOf(
        "uniform sampler2D t;\nvec4 a(vec2 p) { return texture(t, p, 1.0); }\n"
        "vec4 b(vec2 p) { return textureGrad(t, p, vec2(0), vec2(0)); }\n"
        "vec4 c(vec2 p) { return texelFetch(t, ivec2(p), 0); }\n");
    EXPECT_EQ(forbiddenCalls(g, "a", {"texture2D"}).size(), 1u);
    EXPECT_EQ(forbiddenCalls(g, "b", {"textureGrad"}).size(), 1u);
    EXPECT_TRUE(forbiddenCalls(g, "c", {"texture", "textureLod"}).empty());
    EXPECT_TRUE(isTrackedBuiltin("refract") && isTrackedBuiltin("pow") && isTrackedBuiltin("textureProjGradOffset"));
    EXPECT_FALSE(isTrackedBuiltin("reflct"));
    try {
        graphOf("vec3 f(vec3 v) { return v +; }\n");
        FAIL() << "a program glslang cannot parse must throw";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("student.glsl:1"), std::string::npos) << e.what();
    }
}

TEST(GroupScore, StiffGroupsAreAllOrNothingAndAFailingGroupCostsAtLeastItsFloor) {
    TestSpec spec;
    spec.name = "f", spec.points = 10;
    spec.groups = {CaseGroup{"ordinary", 0.6, false, "", {}, 0}, CaseGroup{"stiff", 0.4, true, "", {}, 0}};
    std::vector<FunctionCase> cases(20);
    for (size_t i = 0; i < cases.size(); ++i) cases[i].group = i < 10 ? "ordinary" : "stiff";
    FunctionCheck check;
    check.total = 20;
    check.caseWrong.assign(20, false);
    check.caseError.assign(20, 0);
    EXPECT_DOUBLE_EQ(scoreFunction(spec, cases, check).points, 10);
    check.caseWrong[15] = true;  // one stiff case: the whole 0.4 goes
    EXPECT_DOUBLE_EQ(scoreFunction(spec, cases, check).points, 6);
    check.caseWrong[15] = false;
    check.caseWrong[0] = true;  // one of ten ordinary: 90% right, partial from 50%: 0.8 of (0.6 - 0.15)
    EXPECT_NEAR(scoreFunction(spec, cases, check).points, 10 * (0.4 + 0.8 * 0.45), 0.011);
    for (int i = 0; i < 6; ++i) check.caseWrong[size_t(i)] = true;  // 40% right: below the start of partial credit
    EXPECT_NEAR(scoreFunction(spec, cases, check).points, 4, 1e-9);
    cases[3].group = "unlisted";
    EXPECT_FALSE(scoreFunction(spec, cases, check).problem.empty());
}

}  // namespace
}  // namespace texmap
