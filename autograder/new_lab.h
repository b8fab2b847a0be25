// new_lab.h: `texmap new-lab NN-name`, a new lab from the skeleton in
// docs/templates/new-lab/: one task wired end to end (stub, solution,
// scene, suite, reference, plan, known mistake, variant, handout, figure
// script), which grades as written. docs/adding-a-lab.md says what to
// change in it.
#pragma once
#include <string>
#include <vector>

namespace texmap {

struct NewLab {
    std::string id;     // "05-tiles"
    std::string title;  // "" : from the name ("Tiles")
};

// Writes the lab's files under `root` and returns their paths, relative to
// it. Throws Error, having written nothing, for an id not of the form
// NN-name, a number another lab has, or a file that is already there.
std::vector<std::string> writeNewLab(const std::string& root, const NewLab& lab);

}  // namespace texmap
