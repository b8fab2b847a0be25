// result_formats.h: a grade as text (the student's table and what to fix), JSON
// (our own schema, grader.h's toJson), JUnit XML (for CI) and Gradescope's
// results.json (score, execution_time, output, tests with name, number,
// score, max_score, status, output, visibility).
#pragma once
#include <string>

#include "autograder/grader.h"
#include "framework/files.h"

namespace texmap {

std::string formatText(const GradeResult& r, bool color);
std::string formatJUnit(const GradeResult& r);
nlohmann::json formatGradescope(const GradeResult& r);
std::string formatResult(const GradeResult& r, const std::string& format);  // "text", "json", "junit", "gradescope"

}  // namespace texmap
