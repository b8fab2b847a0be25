// goldens.h: golden images. `texmap goldens` renders every graded scene from
// solutions/ into autograder/golden/<lab>/, with a manifest of what they were
// made from (scene and shader hashes, renderer). Stale goldens are found by
// comparing those hashes with the files as they are now.
#pragma once
#include <string>
#include <vector>

#include "autograder/plan.h"
#include "framework/lab.h"

namespace texmap {

std::string sceneHash(const std::string& scenePath);                   // the scene file and the image files it names
std::string shaderHash(const Lab& lab, const std::string& shaderDir);  // every file of the lab's program

std::string manifestPath(const std::string& lab);  // autograder/golden/<lab>/manifest.json

// Renders the goldens of every plan (or of `labs` only); returns how many.
int makeGoldens(const std::string& backend, const std::vector<std::string>& labs);
// One line per golden that is missing or was made from other files than
// the current ones; empty when all are fresh.
std::vector<std::string> staleGoldens();

}  // namespace texmap
