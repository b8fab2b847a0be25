// grader_test_util.h: planted submissions and private grading roots.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "autograder/grader.h"
#include "framework/tests/test_util.h"

namespace texmap::test {

// Copies solutions/<lab>/ (or the student stubs) into dir/<lab>/, then lets
// `edit` change the text of the one student file.
void plantLab(const std::string& dir, const std::string& lab, bool solution,
              const std::function<void(std::string&)>& edit = nullptr);

// A project root whose labs/, goldens, probes and mistakes are the real
// ones, and whose only plan is `planText` (for lab `lab`). Sets TEXMAP_ROOT
// while it lives.
struct PrivateRoot {
    PrivateRoot(const std::string& lab, const std::string& planText);
    ~PrivateRoot();
    TempDir dir;
};

int run(const std::string& command);
// probeBackend in a child process, so this one never holds a GL context.
bool backendWorksInChild(Backend backend);  // std::system, exit status
std::string readFile(const std::string& path);
std::vector<std::string> lines(const std::string& path);  // a file's lines
// What a test's result says, every hint level included (result_formats.h).
std::string said(const TestResult& t);
// The result of test `id` ("image:plane"); throws Error when there is none.
const TestResult& byId(const GradeResult& r, const std::string& id);

}  // namespace texmap::test
