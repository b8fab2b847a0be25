// tasks.h: the task index. A task is one student function, tagged
// `TODO(L1.3)` in its stub; the same id heads its handout section and is
// named by its plan entries, its function suite and its known mistakes, so
// from any one of them the others can be found (`texmap tasks`).
#pragma once
#include <string>
#include <vector>

#include "autograder/plan.h"
#include "framework/lab.h"

namespace texmap {

bool isTaskId(const std::string& id);  // "L1.3"

// One sentence of a task's contract: the comment between its TODO tag and
// its function, split at sentence ends and semicolons, an indented line
// (a formula) standing alone.
struct ContractSentence {
    std::string text;  // whitespace collapsed
    int line = 0;      // where it starts in the student file
};

struct Task {
    std::string id;
    std::string function, file;    // the student function and its file
    int line = 0;                  // of the function in that file
    std::string handout, section;  // the handout and its heading for this task
    int handoutLine = 0;
    std::vector<std::string> tests;     // plan entries ("function:wrapIndex", "image:plane")
    std::vector<std::string> goldens;   // golden images of those entries
    std::vector<std::string> mistakes;  // known mistakes
    std::string suite;                  // the function suite's signature, if it has one
    std::vector<ContractSentence> contract;
};

// Splits a contract's comment lines (without "//"), numbered from `firstLine`.
std::vector<ContractSentence> contractSentences(const std::vector<std::string>& lines, int firstLine);
// Every sentence of the task's contract that no group, image test or advice
// of `tests` quotes, and every quoted phrase that is in no sentence.
std::vector<std::string> contractProblems(const Task& task, const std::vector<TestSpec>& tests);

// In the order the stubs tag them.
std::vector<Task> taskIndex(const Lab& lab);
// Every part a task lacks and every id that names no task; empty when whole.
std::vector<std::string> taskIndexProblems(const Lab& lab);

}  // namespace texmap
