// runner_panel.h: the lab window's side panel and compile-error banner, as
// functions of what they show. The panel edits the step, the parameters and
// the scene's placements in place; what needs the runner (another scene, a
// sampler change, a mesh change) it hands back as requests, so the runner's
// loop stays the one place where state changes take effect.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "framework/inspection.h"
#include "framework/lab.h"
#include "framework/renderer.h"
#include "framework/scene_panel.h"

namespace texmap {

// What the C and D keys compare the scene with, decided once per frame.
struct Comparison {
    enum class With { Nothing, Solution, Golden };
    With with = With::Nothing;
    const char* name() const;  // "solution", "golden image", or why there is nothing
    bool any() const { return with != With::Nothing; }
};

struct PanelView {
    const Lab& lab;
    Scene& scene;
    SceneRenderer& renderer;
    ScenePanel& scenePanel;
    const std::vector<std::string>& scenes;  // the lab's scene files
    size_t sceneIndex = 0;
    int& step;
    float& gain;
    std::string error;   // the compile error, "" if it compiled
    std::string timing;  // the frame-time lines
    Comparison comparison;
    bool showingReference = false, showingDifference = false, solution = false, lecture = false;
    bool* room = nullptr;   // the room's toggle, where the scene hangs pictures
    bool inspects = false;  // the lab has an inspector (right click)
};

struct PanelRequests {
    int scene = -1;                                            // show this scene of the list instead (-1: stay)
    std::vector<std::pair<std::string, Sampler>> samplerSets;  // a texture's menu changed
    bool meshEdited = false;                                   // the renderer must be made again
};

// Inside an ImGui frame, at the left of a window `height` high.
PanelRequests drawRunnerPanel(PanelView& view, int height);

// The inspector's table at the right of the window: the student's values,
// the solution's beside them (differences in red), the checks. False once
// the student closes it.
bool drawInspectionPanel(const Inspection& inspection, int width, int height, bool lecture);

// A compile error comes first: over the dimmed last good image, a banner
// with file:line: message, across the top of the window.
void drawErrorBanner(const std::string& error, int width, int height, bool lecture);

}  // namespace texmap
