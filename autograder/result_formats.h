// result_formats.h: a grade as text (the student's table and what to fix), JSON
// (our own schema, grader.h's toJson), JUnit XML (for CI) and Gradescope's
// results.json (score, execution_time, output, tests with name, number,
// score, max_score, status, output, visibility).
#pragma once
#include <string>

#include "autograder/grader.h"
#include "framework/files.h"

namespace texmap {

// "What to fix", in order: what kept tests from running at all (a compile
// error, a timeout), then each failing function test no other failing
// function explains (the tests it explains are listed under it), then the
// image tests no function explains. A test a root explains is not in it.
std::vector<const TestResult*> reportOrder(const GradeResult& r);
// Whether two tests were stopped by one cause (a missing file, a compile
// error): the same lab, verdict and message.
bool sameStop(const TestResult& a, const TestResult& b);
// Whether `t` fails because of `root`'s function (t's root is it).
bool explains(const TestResult& root, const TestResult& t);
// One test's result as lines of text, hints up to `level` (grader.h's Hint).
std::string testText(const TestResult& t, int level);
std::string formatText(const GradeResult& r, bool color);
std::string formatJUnit(const GradeResult& r);
nlohmann::json formatGradescope(const GradeResult& r);
std::string formatResult(const GradeResult& r, const std::string& format);  // "text", "json", "junit", "gradescope"

}  // namespace texmap
