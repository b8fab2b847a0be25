// report_html.h: `texmap grade --report DIR`: DIR/index.html, readable
// offline, with the expected image, yours and the amplified difference for
// every scene, and every function test's message.
#pragma once
#include <string>

#include "autograder/grader.h"

namespace texmap {

void writeHtmlReport(const GradeResult& result, const std::string& dir);

}  // namespace texmap
