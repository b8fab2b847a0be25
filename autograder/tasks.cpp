#include "autograder/tasks.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>

#include "autograder/functions.h"
#include "autograder/graded.h"
#include "autograder/mistakes.h"
#include "autograder/plan.h"
#include "framework/files.h"

namespace texmap {

namespace fs = std::filesystem;

bool isTaskId(const std::string& id) {
    return std::regex_match(id, std::regex("L[0-9]+\\.[0-9]+"));
}

static std::string relative(const std::string& path) {
    return fs::relative(path, projectRoot()).string();
}

static std::string collapse(const std::string& text) {
    std::string out;
    for (char c : text) {
        bool space = std::isspace(static_cast<unsigned char>(c));
        if (space && (out.empty() || out.back() == ' ')) continue;
        out += space ? ' ' : c;
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    return out;
}

std::vector<ContractSentence> contractSentences(const std::vector<std::string>& lines, int firstLine) {
    std::vector<ContractSentence> out;
    ContractSentence current;
    auto finish = [&] {
        current.text = collapse(current.text);
        if (!current.text.empty()) out.push_back(current);
        current = ContractSentence{};
    };
    for (size_t k = 0; k < lines.size(); ++k) {
        const std::string& line = lines[k];
        int n = firstLine + int(k);
        bool formula = line.rfind("  ", 0) == 0;  // "//   u = atan(x, z) / (2 pi), ..."
        if (formula) finish();
        for (size_t i = 0; i < line.size(); ++i) {
            if (current.text.find_first_not_of(' ') == std::string::npos) current.line = n;
            current.text += line[i];
            bool end = (line[i] == '.' || line[i] == ';') && (i + 1 == line.size() || line[i + 1] == ' ');
            if (end) finish();
        }
        current.text += ' ';
        if (formula) finish();
    }
    finish();
    return out;
}

std::vector<std::string> contractProblems(const Task& task, const std::vector<TestSpec>& tests) {
    struct Quote {
        std::string phrase, where;
        bool found = false;
    };
    std::vector<Quote> quotes;
    for (const TestSpec& s : tests) {
        if (s.task != task.id) continue;
        for (const CaseGroup& g : s.groups)
            for (const std::string& p : g.contract)
                quotes.push_back({collapse(p), s.id() + " group \"" + g.name + "\""});
        for (const std::string& p : s.contract) quotes.push_back({collapse(p), s.id()});
        for (const std::string& p : s.advice) quotes.push_back({collapse(p), s.id() + " advice"});
    }
    std::vector<std::string> problems;
    for (const ContractSentence& c : task.contract) {
        bool covered = false;
        for (Quote& q : quotes)
            if (!q.phrase.empty() && c.text.find(q.phrase) != std::string::npos) covered = q.found = true;
        if (!covered)
            problems.push_back(task.file + ":" + std::to_string(c.line) + ": " + task.id + "'s contract says \"" +
                               c.text + "\", and no case group, image test or advice in the plan quotes it");
    }
    for (const Quote& q : quotes)
        if (!q.found)
            problems.push_back(task.id + ": " + q.where + " quotes \"" + q.phrase +
                               "\", which is not in the contract in " + task.file);
    return problems;
}

constexpr size_t kLongestTaggedLine = 400;

// The stub's tags: the first `TODO(Lx.y)` of each id, the comment after it
// (the contract) and the function defined after that.
static void readStubs(const Lab& lab, std::vector<Task>& tasks) {
    const std::regex tag("TODO\\((L[0-9]+\\.[0-9]+)\\)"), definition("^\\w+\\s+(\\w+)\\s*\\(");
    for (const std::string& file : lab.studentFiles) {
        std::string path = lab.folder() + "/" + file;
        std::ifstream in(path);
        Task* open = nullptr;
        std::vector<std::string> comment;
        int n = 0, commentLine = 0;
        for (std::string line; std::getline(in, line);) {
            ++n;
            // labs/ is the student's own work: a line of any length is possible,
            // and no tag or definition is that long (a regex over it could
            // overflow the stack).
            if (line.size() > kLongestTaggedLine) continue;
            std::smatch m;
            if (std::regex_search(line, m, tag)) {
                bool known = false;
                for (const Task& t : tasks) known |= t.id == m[1];
                if (!known) {
                    tasks.push_back(Task{m[1], "", relative(path), 0, "", "", 0, {}, {}, {}, "", {}});
                    open = &tasks.back(), comment.clear(), commentLine = n + 1;
                }
            } else if (open && std::regex_search(line, m, definition)) {
                open->function = m[1], open->line = n, open->contract = contractSentences(comment, commentLine);
                open = nullptr;
            } else if (open && line.rfind("//", 0) == 0) {
                comment.push_back(line.substr(line.rfind("// ", 0) == 0 ? 3 : 2));
            }
        }
    }
}

static Task* find(std::vector<Task>& tasks, const std::string& id) {
    for (Task& t : tasks)
        if (t.id == id) return &t;
    return nullptr;
}

static std::string handoutPath(const Lab& lab) {
    return projectRoot() + "/docs/labs/" + lab.id + ".md";
}

std::vector<Task> taskIndex(const Lab& lab) {
    std::vector<Task> tasks;
    readStubs(lab, tasks);
    std::ifstream handout(handoutPath(lab));
    const std::regex heading("^#+\\s+(.*TODO\\((L[0-9]+\\.[0-9]+)\\).*)$");
    int n = 0;
    for (std::string line; std::getline(handout, line);) {
        ++n;
        std::smatch m;
        if (line.size() <= kLongestTaggedLine && std::regex_match(line, m, heading))
            if (Task* t = find(tasks, m[2]); t && t->section.empty())
                t->handout = relative(handoutPath(lab)), t->section = m[1], t->handoutLine = n;
    }
    if (fs::exists(planPath(projectRoot(), lab.id)))
        for (const TestSpec& s : loadPlan(planPath(projectRoot(), lab.id)).tests)
            if (Task* t = find(tasks, s.task)) {
                t->tests.push_back(s.id());
                if (s.kind == "image") t->goldens.push_back(relative(goldenPath(lab.id, s)));
            }
    for (const SolutionChange& m : loadMistakes(lab))
        if (Task* t = find(tasks, m.task)) t->mistakes.push_back(m.name);
    for (const FunctionSuite* s : functionSuites(lab.id))
        if (Task* t = find(tasks, s->task)) t->suite = s->signature;
    return tasks;
}

std::vector<std::string> taskIndexProblems(const Lab& lab) {
    std::vector<std::string> problems;
    std::vector<Task> tasks = taskIndex(lab);
    auto known = [&](const std::string& id) { return find(tasks, id) != nullptr; };
    if (tasks.empty()) problems.push_back(lab.id + ": no TODO(Lx.y) tag in the student files");
    for (const Task& t : tasks) {
        std::string who = lab.id + " " + t.id + " (" + (t.function.empty() ? "?" : t.function) + ")";
        if (t.function.empty()) problems.push_back(who + ": no function follows the tag in " + t.file);
        if (t.section.empty())
            problems.push_back(who + ": no heading with TODO(" + t.id + ") in " + relative(handoutPath(lab)));
        if (t.tests.empty()) problems.push_back(who + ": no plan entry names it");
        if (t.mistakes.empty()) problems.push_back(who + ": no known mistake names it");
        bool functionTest = false;
        for (const std::string& id : t.tests) functionTest |= id.rfind("function:", 0) == 0;
        if (functionTest && t.suite.empty()) problems.push_back(who + ": a function test but no suite for it");
        if (t.contract.empty()) problems.push_back(who + ": no contract (comment) between its tag and the function");
    }
    if (fs::exists(planPath(projectRoot(), lab.id))) {
        TestPlan plan = loadPlan(planPath(projectRoot(), lab.id));
        for (const Task& t : tasks)
            for (std::string& p : contractProblems(t, plan.tests)) problems.push_back(lab.id + " " + p);
        // A group that quotes a clause must have cases to test it with.
        for (const TestSpec& s : plan.tests) {
            const FunctionSuite* suite = s.kind == "function" ? findFunctionSuite(lab.id, s.name) : nullptr;
            if (!suite) continue;
            std::map<std::string, long> count;
            for (const FunctionCase& c : suite->cases()) count[c.group]++;
            for (const CaseGroup& g : s.groups)
                if (!count[g.name])
                    problems.push_back(lab.id + " " + s.id() + " group \"" + g.name +
                                       "\": the suite has no case in it");
        }
    }
    if (fs::exists(planPath(projectRoot(), lab.id)))
        for (const TestSpec& s : loadPlan(planPath(projectRoot(), lab.id)).tests) {
            std::string at = relative(planPath(projectRoot(), lab.id)) + ":" + std::to_string(s.line) + ": " + s.id();
            if (s.task.empty())
                problems.push_back(at + " names no task");
            else if (!known(s.task))
                problems.push_back(at + " names " + s.task + ", which no stub tags");
            if (s.kind == "function") {
                const FunctionSuite* suite = findFunctionSuite(lab.id, s.name);
                if (suite && suite->task != s.task)
                    problems.push_back(at + " says " + s.task + " but its suite says " + suite->task);
            }
        }
    for (const SolutionChange& m : loadMistakes(lab))
        if (!known(m.task)) problems.push_back(relative(m.path) + ": task " + m.task + " is tagged by no stub");
    for (const FunctionSuite* s : functionSuites(lab.id)) {
        const Task* t = find(tasks, s->task);
        if (!t)
            problems.push_back(lab.id + " suite " + s->name() + ": task " + s->task + " is tagged by no stub");
        else if (t->function != s->name())
            problems.push_back(lab.id + " suite " + s->name() + " says " + s->task + ", which tags " + t->function);
    }
    return problems;
}

}  // namespace texmap
