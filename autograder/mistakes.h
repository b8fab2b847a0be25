// mistakes.h: known mistakes. autograder/mistakes/<lab>/<name>.toml is the
// lab's solution with one mistake students really make, written as the
// change itself, and its hint in two levels:
//
//   task = "L1.3"
//   concept = """What the outputs show and the idea (level 1): never the fixed line."""
//   fix = """What to change (level 2), shown only where the course allows it."""
//   [[change]]
//   file = "filters.glsl"
//   find = '''...the solution's lines...'''      (must occur exactly once)
//   replace = '''...the same lines, mistaken...'''
//
// `texmap goldens` records each mistake's signature beside the goldens
// (golden/<lab>/mistakes.json and golden/<lab>/mistakes/<name>/*.png): the
// images of the scenes it gets wrong, and for each function the first cases
// it gets wrong with what it returns there. Grading compares a failed
// result with those signatures, so naming a mistake costs no compiling.
#pragma once
#include <string>
#include <vector>

#include "autograder/plan.h"
#include "framework/lab.h"

namespace texmap {

// One [[change]]: `find` (exactly once in the solution's file) replaced.
struct Edit {
    std::string file, find, replace;
    int line = 0;  // of the [[change]] in the .toml
};

// The lab's solution with edits: a known mistake, whose `text` is its
// level-2 hint (the fix) and `concept` its level-1 hint, or a correct
// variant, whose `text` is the note saying why it is right.
struct SolutionChange {
    std::string name, path, text, concept;
    std::string task;  // the task whose function it changes, "L1.3"
    std::vector<Edit> edits;
};

std::vector<SolutionChange> loadMistakes(const Lab& lab);  // sorted by name; throws Error with file:line
// Correct solutions written another way, autograder/variants/<lab>/<name>.toml,
// in the same format with `note` (why it is right) for `hint`, both read into `text`: each must
// score full marks, the mirror image of a known mistake.
std::vector<SolutionChange> loadVariants(const Lab& lab);
// Writes the lab's student files from `solutionDir` with the mistake applied
// into `outDir`. Throws Error naming the .toml line whose `find` text the
// solution no longer holds exactly once.
void writeMistake(const Lab& lab, const SolutionChange& change, const std::string& solutionDir,
                  const std::string& outDir);
std::string mistakesHash(const Lab& lab);
std::string signaturesPath(const std::string& lab);
std::string mistakeImagePath(const std::string& lab, const std::string& mistake, const TestSpec& test);

}  // namespace texmap
