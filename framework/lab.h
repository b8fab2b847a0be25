// lab.h: what a lab declares. Each labs/NN-name/lab.cpp fills in one Lab and
// registers it; the build picks up every lab folder by itself.
//
// A lab's shaders: the lab's own main files (labs/NN-name/lab.vert and
// lab.frag, never edited by students) followed by the student files, which
// are looked for in a shader folder: labs/NN-name/ (the student's own work),
// solutions/NN-name/, or a submission. Student files come first in the
// fragment stage so the main file can call their functions.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "image.h"
#include "program.h"
#include "scene.h"

namespace texmap {

struct LabStep {
    std::string title;  // shown in the window and in `texmap demo`
    std::string note;   // one line for the lecturer: what to point at
};

struct LabParam {
    std::string name;  // uniform name and [params] key in scenes
    float lo = 0, hi = 1, value = 0;
    std::string help;
};

// Everything per object that a draw needs, computed once by the renderer.
struct DrawState {
    const Scene& scene;
    const ObjectDesc& object;
    glm::mat4 world2eye, eye2clip;
    int step;
};

struct Lab {
    std::string id;                         // folder name, "01-filters"
    std::string title;                      // "Filters and wrapping"
    std::string firstScene;                 // what `texmap run` opens: the lecture's opening picture
    std::vector<std::string> libraryFiles;  // the lab's own helpers, before the student files
    std::vector<std::string> studentFiles;  // fragment-stage files, in order
    std::vector<LabStep> steps;             // step N is steps[N-1]
    std::vector<LabParam> params;
    // Uniforms beyond the common set (see renderer.h), e.g. model2picture.
    std::function<void(Program&, const DrawState&)> setUniforms;

    std::string folder() const;  // <root>/labs/<id>
    // <folder>/scenes/<name>.toml; a path to an existing file is returned as it is.
    std::string scenePath(const std::string& name) const;
    // The one rule for the step a scene renders at: `wanted` when it is > 0,
    // else the scene's own `step`, else the last. Throws Error naming the
    // scene when that step is not one of the lab's.
    int stepFor(const Scene& scene, int wanted = 0) const;
    // The lab's program with the student files from `shaderDir`.
    ProgramFiles programFiles(const std::string& shaderDir) const;
    int lastStep() const { return int(steps.size()); }
};

// Registration: `static const bool registered = registerLab(makeLab());`
bool registerLab(Lab lab);
const std::vector<Lab>& allLabs();
const Lab& findLab(const std::string& id);  // also accepts "01" or "filters"; throws Error

// Share of pixels in `image` that show the TODO placeholder (magenta, the
// TODO_COLOR of every lab's common.glsl): unfinished work, not a wrong answer.
double placeholderShare(const OIIO::ImageBuf& image);

// The repository root: $TEXMAP_ROOT, else the source tree this was built from.
std::string projectRoot();
// Where a lab's student files are for `--solution` / `--shaders DIR` / neither.
// DIR may hold the lab folders (a submission of labs/) or the files themselves.
std::string shaderDir(const Lab& lab, bool solution, const std::string& shaders);
// Throws Error naming the first student file in `dir` that the grader would
// refuse (a link, too large, binary: files.h), so the window and `render`
// never run what grading will not accept.
void checkStudentFiles(const Lab& lab, const std::string& dir);

}  // namespace texmap
