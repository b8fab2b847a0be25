// The student copy as a student gets it: nothing in it an answer could be
// read from, and, built from scratch, every command its README and handouts
// show works there.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "autograder/export.h"
#include "autograder/glsl_source.h"
#include "autograder/tests/grader_test_util.h"

namespace texmap {
namespace {

namespace fs = std::filesystem;
const std::string kRoot = TEXMAP_SOURCE_DIR;

// Code reduced to what it does: comments and spacing gone, and every name
// but the languages' own words and built-ins renamed in order of first use,
// so `return floor(uv * s)` and `return floor(p * n)` read the same.
std::vector<std::string> meaning(const std::string& code) {
    static const std::set<std::string> keep = {
        "return",  "if",      "else",       "for",         "while",      "do",          "break", "continue",  "switch",
        "case",    "default", "const",      "in",          "out",        "inout",       "true",  "false",     "void",
        "bool",    "int",     "float",      "double",      "long",       "auto",        "vec2",  "vec3",      "vec4",
        "ivec2",   "ivec3",   "ivec4",      "mat3",        "mat4",       "std",         "glm",   "dvec2",     "dvec3",
        "dvec4",   "abs",     "sign",       "floor",       "ceil",       "fract",       "mod",   "min",       "max",
        "clamp",   "mix",     "sqrt",       "pow",         "log2",       "log",         "exp2",  "sin",       "cos",
        "asin",    "acos",    "atan",       "atan2",       "length",     "dot",         "cross", "normalize", "reflect",
        "refract", "texture", "textureLod", "textureGrad", "texelFetch", "textureSize", "dFdx",  "dFdy",      "fwidth",
        "isnan",   "isinf",   "fmod",       "lround",      "round",      "trunc"};
    std::vector<std::string> tokens;
    std::map<std::string, std::string> renamed;
    const std::string text = stripComments(code);
    for (size_t i = 0; i < text.size();) {
        unsigned char c = static_cast<unsigned char>(text[i]);
        if (std::isspace(c)) {
            ++i;
        } else if (std::isalpha(c) || c == '_') {
            size_t j = i;
            while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_')) ++j;
            std::string word = text.substr(i, j - i);
            if (!keep.count(word)) {
                auto it = renamed.find(word);
                word = it != renamed.end() ? it->second : (renamed[word] = "$" + std::to_string(renamed.size()));
            }
            tokens.push_back(word), i = j;
        } else if (std::isdigit(c) || (c == '.' && i + 1 < text.size() && std::isdigit(text[i + 1]))) {
            size_t j = i;
            while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '.')) ++j;
            tokens.push_back(text.substr(i, j - i)), i = j;
        } else {
            tokens.push_back(std::string(1, text[i])), ++i;
        }
    }
    return tokens;
}

// Every block that follows `)` or `const` (function bodies, and the bodies
// of ifs and loops inside them), each reduced on its own.
std::vector<std::vector<std::string>> blocks(const std::string& code) {
    std::vector<std::vector<std::string>> out;
    const std::string text = stripComments(code);
    for (size_t open = text.find('{'); open != std::string::npos; open = text.find('{', open + 1)) {
        size_t before = text.find_last_not_of(" \t\r\n", open == 0 ? 0 : open - 1);
        bool body = before != std::string::npos && open > 0 &&
                    (text[before] == ')' || (before >= 4 && text.compare(before - 4, 5, "const") == 0));
        if (!body) continue;
        int depth = 0;
        size_t close = open;
        for (; close < text.size(); ++close) {
            if (text[close] == '{') depth++;
            if (text[close] == '}' && --depth == 0) break;
        }
        if (close < text.size()) out.push_back(meaning(text.substr(open + 1, close - open - 1)));
    }
    return out;
}

bool isCode(const fs::path& p) {
    static const std::set<std::string> ext = {".cpp", ".h", ".glsl", ".frag", ".vert", ".sh", ".py", ".js", ".html"};
    return ext.count(p.extension().string()) > 0;
}

// The answers: each solution function the stub does not already hold, and
// every block of the C++ references; short blocks say too little to count.
std::vector<std::pair<std::string, std::vector<std::string>>> answers() {
    std::vector<std::pair<std::string, std::vector<std::string>>> out;
    for (const auto& lab : fs::directory_iterator(kRoot + "/solutions"))
        for (const auto& f : fs::directory_iterator(lab.path())) {
            GlslSource solution = readGlsl(test::readFile(f.path().string()));
            GlslSource stub = readGlsl(
                test::readFile(kRoot + "/labs/" + lab.path().filename().string() + "/" + f.path().filename().string()));
            for (const auto& [name, fn] : solution.functions) {
                auto it = stub.functions.find(name);
                if (it != stub.functions.end() && meaning(it->second.body) == meaning(fn.body)) continue;
                out.push_back({f.path().string() + " " + name, meaning(fn.body)});
            }
        }
    for (const auto& f : fs::directory_iterator(kRoot + "/autograder/reference"))
        if (isCode(f.path()))
            for (auto& b : blocks(test::readFile(f.path().string()))) out.push_back({f.path().string(), b});
    std::vector<std::pair<std::string, std::vector<std::string>>> long_;
    for (auto& a : out)
        if (a.second.size() >= 12) long_.push_back(a);
    return long_;
}

TEST(StudentCopy, HoldsNoAnswerInAnyFormNorAHiddenTestsExpectedImage) {
    test::TempDir dir;
    const std::string out = dir.path + "/class";
    exportStudent(out);
    auto secret = answers();
    ASSERT_GT(secret.size(), 15u) << "the answers were not found: the check would check nothing";
    EXPECT_FALSE(fs::exists(out + "/autograder/reference"));
    EXPECT_FALSE(fs::exists(out + "/web/tests")) << "the web test hands the page the solutions";
    EXPECT_TRUE(fs::is_regular_file(out + "/autograder/cases/01-filters.json"));
    int files = 0;
    for (const auto& e : fs::recursive_directory_iterator(out)) {
        if (!e.is_regular_file() || !isCode(e.path())) continue;
        files++;
        for (const auto& b : blocks(test::readFile(e.path().string())))
            for (const auto& [where, tokens] : secret)
                EXPECT_NE(b, tokens) << e.path() << " holds the answer of " << where;
    }
    EXPECT_GT(files, 50);
    // The recorded cases are of visible tests only, and a sample of each group.
    nlohmann::json cases = nlohmann::json::parse(test::readFile(out + "/autograder/cases/01-filters.json"));
    int heldBack = 0;
    for (auto& [task, suite] : cases["suites"].items()) {
        std::map<std::string, int> perGroup;
        for (const auto& c : suite["cases"]) perGroup[c["group"].get<std::string>()]++;
        for (auto& [group, n] : perGroup) EXPECT_LE(n, int(kVisibleCasesPerGroup)) << task << " " << group;
        heldBack += suite["cases"].size() < suite["all"].get<size_t>();
    }
    EXPECT_GE(heldBack, 3) << "the sampler suites keep most of their cases for the course's grader";
    // Hidden tests: neither their goldens nor any image equal to one.
    EXPECT_FALSE(fs::exists(out + "/autograder/golden/02-faces/seam-closeup@5.png"));
}

TEST(StudentCopy, TheMeaningCheckSeesARenamedCopy) {
    // The same body with other names and spacing reads the same; another
    // formula does not.
    std::string a = "int f(int i, int n) { int m = i % n; return m < 0 ? m + n : m; }";
    std::string b = "int g(int k,int size){int r=k%size;   return r<0 ? r+size : r; }";
    std::string c = "int g(int k, int size) { return int(mod(float(k), float(size))); }";
    EXPECT_EQ(blocks(a), blocks(b));
    EXPECT_NE(blocks(a), blocks(c));
}

// Every texmap command in code spans (which may wrap) and code blocks,
// however it is spelt (`./texmap`, `texmap`, `$TEXMAP`, `build/release/texmap`),
// as `./texmap ...`: a command shown in a form that fails in the copy is a
// command that fails.
std::vector<std::string> documentedCommands(const std::string& markdown) {
    static const std::regex program(R"(^(?:\$\{?TEXMAP\}?|(?:\./)?build/[a-z]+/texmap|(?:\./)?texmap) )");
    std::vector<std::string> out;
    bool block = false;
    std::istringstream lines(markdown);
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("```", 0) == 0) {
            block = !block;
            continue;
        }
        line = std::regex_replace(line, std::regex("^\\s*\\$ "), "");  // a shell prompt
        if (block && std::regex_search(line, program)) out.push_back(line.substr(0, line.find('#')));
    }
    std::string spans = std::regex_replace(markdown, std::regex("\n"), " ");
    // In prose a bare `texmap bench` names a verb; a command there has a path.
    std::regex span(R"(`((?:\$\{?TEXMAP\}?|(?:\./)?build/[a-z]+/texmap|\./texmap) [^`]+)`)");
    for (auto it = std::sregex_iterator(spans.begin(), spans.end(), span); it != std::sregex_iterator(); ++it)
        out.push_back((*it)[1]);
    for (std::string& c : out) {
        c = std::regex_replace(c, program, "./texmap ");
        c = std::regex_replace(c, std::regex("\\s+"), " ");
        c = std::regex_replace(c, std::regex("^ +| +$"), "");
    }
    return out;
}

TEST(StudentCopy, FindsEveryCommandHoweverItIsSpelt) {
    std::string md =
        "Run `./texmap run 01-filters` or `$TEXMAP grade`; `texmap bench` is a verb.\n```\n$TEXMAP render 03-mirror "
        "plane -o a.png\n"
        "build/release/texmap info   # the renderer\n$ ./texmap tasks\nls texmap/\n```\n";
    std::vector<std::string> want = {"./texmap render 03-mirror plane -o a.png", "./texmap info", "./texmap tasks",
                                     "./texmap run 01-filters", "./texmap grade"};
    EXPECT_EQ(documentedCommands(md), want);
}

TEST(StudentCopy, BuildsFromScratchGradesAndRunsEveryCommandItsDocumentsShow) {
    ASSERT_TRUE(test::ensureDisplay());
    test::TempDir dir;
    const std::string out = dir.path + "/class";
    exportStudent(out);
    const std::string env = "cd " + out + " && TEXMAP_SKIP_INSTALL=1 TEXMAP_ROOT= ";
    // The first grade builds the program (and only the program) from nothing.
    ASSERT_EQ(test::run(env + "./texmap grade --format json > stubs.json 2> build.log"), 0)
        << test::readFile(out + "/build.log");
    EXPECT_TRUE(fs::exists(out + "/build/release/texmap"));
    EXPECT_FALSE(fs::exists(out + "/build/release/framework/tests/image_test")) << "grading built the test programs";
    nlohmann::json stubs = nlohmann::json::parse(test::readFile(out + "/stubs.json"));
    EXPECT_EQ(stubs["score"].get<double>(), 0) << "untouched stubs";
    // The solutions, copied in for this test only, earn every point there is.
    for (const Lab& lab : allLabs()) test::plantLab(dir.path + "/mine", lab.id, true);
    ASSERT_EQ(test::run(env + "./texmap grade --shaders " + dir.path + "/mine --format json > mine.json"), 0);
    nlohmann::json mine = nlohmann::json::parse(test::readFile(out + "/mine.json"));
    double max = 0;
    for (const auto& t : mine["tests"]) max += t["max_score"].get<double>();
    EXPECT_GT(max, 0);
    EXPECT_DOUBLE_EQ(mine["score"].get<double>(), max) << test::readFile(out + "/mine.json");

    // Every command the README and the handouts show, placeholders filled in.
    std::vector<std::string> commands = documentedCommands(test::readFile(out + "/README.md"));
    for (const auto& h : fs::directory_iterator(out + "/docs/labs")) {
        std::string md = test::readFile(h.path().string());
        for (std::string c : documentedCommands(md)) {
            bool lab2 = h.path().filename().string().rfind("02-", 0) == 0;
            c = std::regex_replace(c, std::regex("\\bSCENE\\b"), lab2 ? "square" : "plane");
            c = std::regex_replace(c, std::regex("--step N\\b"), "--step 2");
            commands.push_back(c);
        }
        // The handout's own scene for checking numbers by hand.
        std::smatch m;
        if (std::regex_search(md, m, std::regex("Save this as `q.toml`:\\s*```toml\\n([^`]*)```")))
            std::ofstream(out + "/q.toml") << m[1];
    }
    // The browser build, from nothing as the first grade was: it needs no
    // solution (the site is packed from this copy) and holds none.
    ASSERT_EQ(test::run(env + "./texmap web > web-build.log 2>&1"), 0) << test::readFile(out + "/web-build.log");
    EXPECT_TRUE(fs::is_regular_file(out + "/build/web/texmap-web.wasm"));
    std::set<std::string> seen;
    int ran = 0;
    for (std::string c : commands) {
        if (!seen.insert(c).second) continue;
        ran++;
        // A server runs until it is stopped, as a window does; on a port the system picks here.
        if (c == "./texmap web --serve") c += " --port 0";
        bool window = c.rfind("./texmap run", 0) == 0 || c.rfind("./texmap demo", 0) == 0 ||
                      c.rfind("./texmap web --serve", 0) == 0;
        // A window runs until it is closed: alive after 5 s and no error is a pass.
        std::string line = env + (window ? "timeout 5 " : "") + c + " > cmd.log 2>&1";
        int status = test::run(line);
        std::string log = test::readFile(out + "/cmd.log");
        if (window) {
            EXPECT_EQ(status, 124) << c << " ended early:\n" << log;
        } else if (c.rfind("./texmap compare", 0) == 0) {
            EXPECT_TRUE(status == 0 || status == 1) << c << ":\n" << log;  // 1: the images differ
        } else {
            EXPECT_EQ(status, 0) << c << ":\n" << log;
        }
        EXPECT_EQ(log.find("error"), std::string::npos) << c << ":\n" << log;
    }
    EXPECT_GE(ran, 10);
}

}  // namespace
}  // namespace texmap
