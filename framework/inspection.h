// inspection.h: what the inspector found at one pixel, as the window and
// `texmap render --inspect` show it: the lecture's quantities there, each
// as the student's functions compute it and (where the course has them)
// as the solution's do; the checks that need no answer; and the figure's
// vectors and rays as segments in world space. The layer that knows the
// function tests fills it in (autograder/inspect.h).
#pragma once
#include <functional>
#include <glm/glm.hpp>
#include <map>
#include <string>
#include <vector>

#include "framework/scene.h"

namespace texmap {

struct InspectedQuantity {
    std::string name;              // "r = reflectEye(n, v)"
    std::vector<double> yours;     // empty: not computed (a stub, a step without it)
    std::vector<double> solution;  // empty: no solution here
    std::string note;              // "hit", "miss: behind the eye", "14.5 deg, critical 24.6"
    bool differs = false;          // yours and the solution's disagree beyond rounding
};

// A check of the student's values that needs no answer: |r| = 1, the angle
// in equals the angle out, Snell's law, weights that add to 1.
struct InspectedCheck {
    std::string what;
    bool holds = true;
    std::string detail;  // the numbers behind it
};

struct InspectedSegment {
    glm::vec3 from{0}, to{0};  // world space
    glm::vec3 color{1};
    std::string label;  // drawn at `to`: "n", "v", "r", "p + s r"
};

struct Inspection {
    int x = -1, y = -1;    // the pixel, from the scene image's top-left
    bool covered = false;  // the object covers it (else: only the background there)
    std::string heading;   // "03-mirror, scene mirror, step 5, pixel (96, 108)"
    std::vector<InspectedQuantity> quantities;
    std::vector<InspectedCheck> checks;
    std::vector<InspectedSegment> segments;
    std::string error;  // why nothing could be computed (a compile error), "" if it was
};

// What the window asks the inspector about: the scene as shown (camera,
// samplers, the scene panel's edits), the step and parameters, the pixel.
struct InspectRequest {
    const Scene* scene = nullptr;
    int step = 1;
    // Parameters set over the lab's defaults and the scene's [params] (the
    // window's sliders); empty: those alone, as a headless render has them.
    std::map<std::string, float> params;
    int x = 0, y = 0;
    std::string shaders;  // the student files' folder
    bool solution = false;
};
using Inspector = std::function<Inspection(const InspectRequest&)>;

// The quantities and checks as lines of text, for the terminal and `render --inspect`.
std::string inspectionText(const Inspection& inspection);
// One quantity's values to `digits` significant digits, "(x, y, z)" for several.
std::string showNumbers(const std::vector<double>& values, int digits);

}  // namespace texmap
