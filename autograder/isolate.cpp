#include "autograder/isolate.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>

#include "autograder/glsl_source.h"
#include "autograder/probe.h"
#include "autograder/root_cause.h"
#include "framework/error.h"
#include "framework/files.h"

namespace texmap {

namespace {

bool identChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

// Every whole identifier of `names` renamed, except a member (after '.').
std::string renameEverywhere(const std::string& text, const std::map<std::string, std::string>& names) {
    std::string out;
    for (size_t i = 0; i < text.size();) {
        if (!identChar(text[i]) || (i > 0 && identChar(text[i - 1]))) {
            out += text[i++];
            continue;
        }
        size_t j = i;
        while (j < text.size() && identChar(text[j])) ++j;
        std::string word = text.substr(i, j - i);
        auto it = names.find(word);
        out += it != names.end() && !(i > 0 && text[i - 1] == '.') ? it->second : word;
        i = j;
    }
    return out;
}

// The declaration of the function defined at `at`: its line, up to the brace.
std::string headerAt(const std::string& text, size_t at) {
    size_t start = text.rfind('\n', at);
    start = start == std::string::npos ? 0 : start + 1;
    return text.substr(start, text.find('{', at) - start);
}

bool isStudentFile(const Lab& lab, const std::string& dir, const ShaderFile& f) {
    for (const std::string& s : lab.studentFiles)
        if (f.path == dir + "/" + s) return true;
    return false;
}

}  // namespace

std::vector<size_t> definitionsOf(const std::string& text, const std::string& name) {
    std::vector<size_t> at;
    int depth = 0;
    bool lineStart = true;
    for (size_t i = 0; i < text.size(); ++i) {
        char c = text[i];
        if (lineStart && c == '#') {  // a preprocessor line, continued lines and all
            while (i < text.size() && text[i] != '\n') i += text[i] == '\\' && i + 1 < text.size() ? 2 : 1;
            continue;
        }
        if (c == '\n') lineStart = true;
        if (!std::isspace(static_cast<unsigned char>(c))) lineStart = false;
        if (c == '{') depth++;
        if (c == '}') depth = std::max(0, depth - 1);
        if (depth != 0 || !identChar(c) || (i > 0 && identChar(text[i - 1]))) continue;
        size_t j = i;
        while (j < text.size() && identChar(text[j])) ++j;
        if (text.compare(i, j - i, name) != 0 || j - i != name.size()) {
            i = j - 1;
            continue;
        }
        size_t k = text.find_first_not_of(" \t\r\n", j);
        if (k == std::string::npos || text[k] != '(') continue;
        int parens = 0;
        for (; k < text.size(); ++k) {
            if (text[k] == '(') parens++;
            if (text[k] == ')' && --parens == 0) break;
        }
        size_t after = k < text.size() ? text.find_first_not_of(" \t\r\n", k + 1) : std::string::npos;
        if (after != std::string::npos && text[after] == '{') at.push_back(i);
        i = j - 1;
    }
    return at;
}

IsolatedFunction isolateFunction(const Lab& lab, const std::string& shaderDir, const std::string& solutionDir,
                                 const std::string& function, const std::set<std::string>& taskFunctions) {
    IsolatedFunction out;
    std::vector<ShaderFile> files = lab.functionFiles(shaderDir), solution = lab.functionFiles(solutionDir);
    CallsByName yours = studentCalls(files), theirs = studentCalls(solution);
    if (yours.empty() || theirs.empty()) return out;
    // What `function` reaches: in the student's calls, then whatever the
    // course's versions of those reach in turn.
    std::set<std::string> replaced;
    std::vector<std::string> todo;
    auto add = [&](const CallsByName& calls, const std::string& from) {
        for (const std::string& g : reachable(calls, from))
            if (g != function && taskFunctions.count(g) && replaced.insert(g).second) todo.push_back(g);
    };
    add(yours, function);
    while (!todo.empty()) {
        std::string g = todo.back();
        todo.pop_back();
        add(theirs, g);
    }
    if (replaced.empty()) return out;

    // The course's functions: every one but those renamed out of the way.
    std::string course;
    for (const ShaderFile& f : solution)
        if (isStudentFile(lab, solutionDir, f)) course += stripComments(f.text) + "\n";
    std::map<std::string, std::string> aside;
    for (const auto& [name, calls] : theirs)
        if (!replaced.count(name) && !definitionsOf(course, name).empty()) aside[name] = "texmap_course_" + name;
    course = renameEverywhere(course, aside);
    std::string declarations;
    for (const std::string& g : replaced) {
        std::vector<size_t> at = definitionsOf(course, g);
        if (at.size() != 1) return {};  // an overload: not one declaration to give
        declarations += headerAt(course, at[0]) + ";\n";
    }
    // The student's definitions of those renamed, in place: lines stay put.
    bool first = true;
    for (const ShaderFile& f : files) {
        if (!isStudentFile(lab, shaderDir, f)) {
            out.files.push_back(f);
            continue;
        }
        if (first) out.files.push_back({"the course's declarations", declarations}), first = false;
        std::string text = f.text, blank = stripComments(f.text);
        std::vector<std::pair<size_t, std::string>> renames;
        for (const std::string& g : replaced)
            for (size_t at : definitionsOf(blank, g)) renames.push_back({at, g});
        std::sort(renames.rbegin(), renames.rend());
        for (const auto& [at, g] : renames) text.replace(at, g.size(), "texmap_yours_" + g);
        out.files.push_back({f.path, text});
    }
    std::string names;
    for (const std::string& g : replaced) names += (names.empty() ? "" : ", ") + g;
    out.files.push_back({"the course's " + names, course});
    out.replaced.assign(replaced.begin(), replaced.end());
    return out;
}

Program isolatedProbe(const Lab& lab, const TestPlan& plan, const FunctionSuite& suite, const std::string& shaderDir,
                      std::vector<std::string>& isolatedFrom) {
    namespace fs = std::filesystem;
    isolatedFrom.clear();
    const std::string solutions = projectRoot() + "/solutions/" + lab.id;  // absent in a student copy
    std::error_code ec;
    if (fs::is_directory(solutions) && !fs::equivalent(solutions, shaderDir, ec)) {
        std::set<std::string> taskFunctions;
        for (const TestSpec& t : plan.tests)
            if (t.kind == "function") taskFunctions.insert(t.name);
        IsolatedFunction iso = isolateFunction(lab, shaderDir, solutions, suite.name(), taskFunctions);
        if (!iso.replaced.empty()) try {
                Program p = compileProbe(suite, iso.files);
                isolatedFrom = iso.replaced;
                return p;
            } catch (const Error&) {
                // Read some other way than the course's files expect: grade it whole.
            }
    }
    return compileProbe(lab, suite, shaderDir);
}

}  // namespace texmap
