// runner.h: the lab runner window (`texmap run`, `texmap demo`).
//
// Draws the lab's scene off-screen at the scene's own size (so what you see
// is what the grader sees), shows it scaled to the window, and around it a
// Dear ImGui panel: steps, parameters, each texture's filter / wrap /
// anisotropy / LOD bias, and the shader's compile error if there is one.
//
// Keys: Left/Right or 1-9 step; C compare with the reference (the solution,
// or the golden image where solutions/ is absent); D amplified difference;
// S screenshot (PNG of the scene image); R reset camera; H hide the panel;
// O the room (the hung pictures, where they hang); right click (or I held
// over a pixel) the inspector; Esc quit. Saving a student file recompiles
// at once.
#pragma once
#include <functional>
#include <string>

#include "framework/inspection.h"

namespace texmap {

struct RunOptions {
    std::string lab;
    std::string scene;  // name in the lab's scenes/, or a path; empty: the first one
    bool solution = false;
    std::string shaders;
    int step = 0;               // 0: the scene's step, else the lab's last
    std::string screenshotDir;  // empty: <root>/screenshots, which git ignores
    bool lecture = false;       // `texmap demo`: large step titles, solution by default
    // The golden image for a scene (by name) at a step, "" if none: the
    // application asks the grader, which owns them.
    std::function<std::string(const std::string& scene, int step)> goldenFor;
    // The lecture's quantities at a pixel (right click), where the layer
    // that knows the function tests has them for this lab; empty: none.
    Inspector inspector;
    // Where the window is in a page (web/): told of each file the S key
    // wrote, and of each compile of the student's files ("" when it built).
    std::function<void(const std::string& path)> saved;
    std::function<void(const std::string& error)> compiled;
};

int runLab(const RunOptions& options);
// The page (web/) wrote a student file: the window reads the files again at
// its next frame, as it does natively when a file's time changes.
void reloadStudentFiles();

}  // namespace texmap
