// inspect.h: the inspector (`texmap render --inspect X,Y`, the window's
// right click). For one pixel of a lab 3 or lab 4 scene it reads the
// surface point and normal the rasterizer gave that pixel, then follows the
// lecture's figure through the student's own functions, each called through
// the probe its function test uses: n, v, r, each hung picture's p', r', s
// and xy, the nearest hit; in lab 4 the path through the stone, each exit
// or total internal reflection against the critical angle, Schlick's and
// the exact reflected share, and each colour's index with dispersion.
// Where solutions/ is here the solution's values stand beside the student's.
#pragma once
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "framework/inspection.h"
#include "framework/lab.h"
#include "framework/program.h"

namespace texmap {

// Programs the inspector compiled (probes, and the renders it reads the
// pixel from), kept by whoever holds this between inspections: the window.
// It must go while their GL context is still current.
struct InspectorCache {
    std::map<std::string, Program> programs;
};

// Needs a current GL context. Throws Error for a lab it cannot inspect.
Inspection inspectPixel(const Lab& lab, const InspectRequest& request, InspectorCache* cache = nullptr);
bool canInspect(const Lab& lab);

nlohmann::json inspectionJson(const Inspection& inspection);

}  // namespace texmap
