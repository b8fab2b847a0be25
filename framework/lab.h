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
#include <map>
#include <string>
#include <vector>

#include "framework/image.h"
#include "framework/program.h"
#include "framework/scene.h"
#include "framework/texture.h"

namespace texmap {

struct LabStep {
    std::string title;  // shown in the window and in `texmap demo`
    std::string note;   // one line for the lecturer: what to point at
    // The textures this step reads through texture(), the hardware sampler:
    // they are drawn with their own sampler state. Every other texture is
    // bound with one canonical sampler object (texelFetch ignores filter and
    // wrap), so scenes that differ only in those share one compiled shader.
    std::vector<std::string> hardware;
};

// What a draw fixes at compile time: the step, and what a lab's `defines`
// reads of the scene as it is now (the window's menus change samplers and
// parameters; the scene itself is read as loaded or edited).
struct Specialization {
    int step = 1;
    const Scene* scene = nullptr;
    // A texture's sampler; null where the scene has no such texture.
    std::function<const Sampler*(const std::string&)> sampler = [](const std::string&) -> const Sampler* {
        return nullptr;
    };
    const std::map<std::string, float>* params = nullptr;  // the lab's parameters, as set
    float param(const std::string& name) const;
    int pictures() const { return scene ? int(scene->pictures.size()) : 0; }  // the scene's [[picture]]s
    // The scene's first object's mesh ("" for none).
    std::string mesh() const { return scene && !scene->objects.empty() ? scene->objects[0].mesh : ""; }
};

struct LabParam {
    // What the value means, for the window's widget: a switch is 0 or 1, a
    // count a whole number; the uniform is a float either way.
    enum class Kind { Real, Count, Switch };
    std::string name;  // uniform name and [params] key in scenes
    float lo = 0, hi = 1, value = 0;
    std::string help;
    Kind kind = Kind::Real;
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
    // Student files of an earlier lab that this lab's main file calls, as
    // "03-mirror/mirror.glsl": lab 4 hits lab 3's pictures with the student's
    // own intersectPicture. Before this lab's student files; see borrowedPath.
    std::vector<std::string> borrowedFiles;
    std::vector<LabStep> steps;  // step N is steps[N-1]
    std::vector<LabParam> params;
    // Uniforms beyond the common set (see renderer.h), e.g. model2picture.
    std::function<void(Program&, const DrawState&)> setUniforms;
    // Lines after "#define STEP n" for a draw: the scene's choices a step's
    // program is compiled for ("#define TEX1_MIN_FILTER 0x2703"), so it
    // holds no branch the scene cannot take. Empty: the step alone.
    std::function<std::string(const Specialization&)> defines;

    std::string folder() const;  // <root>/labs/<id>
    // <folder>/scenes/<name>.toml; a path to an existing file is returned as it is.
    std::string scenePath(const std::string& name) const;
    // The one rule for the step a scene renders at: `wanted` when it is > 0,
    // else the scene's own `step`, else the last. Throws Error naming the
    // scene when that step is not one of the lab's.
    int stepFor(const Scene& scene, int wanted = 0) const;
    // Where a borrowed file is for the student files in `shaderDir`: in that
    // folder itself (a staged submission holds it there), else beside it in
    // the other lab's folder (labs/03-mirror for labs/04-diamond).
    std::string borrowedPath(const std::string& shaderDir, const std::string& borrowed) const;
    // The lab's program with the student files from `shaderDir`.
    ProgramFiles programFiles(const std::string& shaderDir) const;
    // The lab's helpers and the student files from `shaderDir`, read: the
    // fragment-stage code a probe or a compile check puts its own main after.
    std::vector<ShaderFile> functionFiles(const std::string& shaderDir) const;
    int lastStep() const { return int(steps.size()); }
    // "#define STEP n\n" and the lab's own defines: what a program is compiled with.
    std::string definesFor(const Specialization& s) const;
    // Whether step `step` samples `texture` with the hardware (LabStep::hardware).
    bool samplesWithHardware(int step, const std::string& texture) const;
};

// Registration: `static const bool registered = registerLab(makeLab());`
bool registerLab(Lab lab);
const std::vector<Lab>& allLabs();
const Lab& findLab(const std::string& id);  // also accepts "01" or "filters"; throws Error

// Share of pixels in `image` that show the TODO placeholder (magenta, the
// TODO_COLOR of every lab's common.glsl): unfinished work, not a wrong answer.
double placeholderShare(const Image& image);

// The repository root: $TEXMAP_ROOT, else the source tree this was built from.
std::string projectRoot();
// Where a lab's student files are for `--solution` / `--shaders DIR` / neither.
// DIR may hold the lab folders (a submission of labs/) or the files themselves.
std::string shaderDir(const Lab& lab, bool solution, const std::string& shaders);

// The scene the benchmarks show `step` with: the lab's first scene if it
// is set to that step, else the first by name that is, else the first
// scene. Its name in the lab's scenes/.
std::string sceneShowingStep(const Lab& lab, int step);
// Throws Error naming the first student file in `dir` that the grader would
// refuse (a link, too large, binary: files.h), so the window and `render`
// never run what grading will not accept.
void checkStudentFiles(const Lab& lab, const std::string& dir);

}  // namespace texmap
