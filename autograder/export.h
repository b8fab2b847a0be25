// export.h: the repository a class receives. Everything but solutions/,
// the known mistakes, hidden tests (dropped from the plans) and their
// golden images; the build directory and git history stay behind too.
#pragma once
#include <string>

namespace texmap {

struct ExportSummary {
    int files = 0, hiddenTests = 0;
};

ExportSummary exportStudent(const std::string& outDir);

}  // namespace texmap
