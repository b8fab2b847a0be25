// mistakes.h: known mistakes. autograder/mistakes/<lab>/<name>/ holds the
// lab's student files with one mistake students really make, and hint.txt.
//
// `texmap goldens` records each mistake's signature beside the goldens
// (golden/<lab>/mistakes.json and golden/<lab>/mistakes/<name>/*.png): the
// images of the scenes it gets wrong, and for each function the first cases
// it gets wrong with what it returns there. Grading compares a failed
// result with those signatures, so naming a mistake costs no compiling.
#pragma once
#include <string>
#include <vector>

#include "lab.h"
#include "plan.h"

namespace texmap {

struct Mistake {
    std::string name, dir, hint;
};

std::vector<Mistake> loadMistakes(const Lab& lab);  // sorted by name; folders without hint.txt are skipped
std::string mistakesHash(const Lab& lab);
std::string signaturesPath(const std::string& lab);
std::string mistakeImagePath(const std::string& lab, const std::string& mistake, const TestSpec& test);

}  // namespace texmap
