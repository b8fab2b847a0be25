// export.h: the repository a class receives. Everything but solutions/,
// the references (autograder/reference/: the answers in C++), the known
// mistakes, hidden tests (dropped from the plans) and their golden images;
// the build directory and git history stay behind too. In the references'
// place go the visible function-test cases with their expected outputs
// (autograder/cases/<lab>.json), at most kVisibleCasesPerGroup per group.
#pragma once
#include <cstddef>
#include <string>

namespace texmap {

inline constexpr size_t kVisibleCasesPerGroup = 100;

struct ExportSummary {
    int files = 0, hiddenTests = 0;
    long recordedCases = 0;
};

ExportSummary exportStudent(const std::string& outDir);

}  // namespace texmap
