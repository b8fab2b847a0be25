// Lab 4's function tests as the student sees them: the signatures, and how
// the refraction and the exits are tested as the lab uses them. Cases and
// expected values: autograder/reference/, or the recorded visible cases.
#include "autograder/functions.h"

namespace texmap {
namespace {

// On a miss only the -1 counts: any negative answer reads -1 (the lab's
// loop takes only s >= 0).
const char* kSphereExitApplied = R"(float sphereExitApplied(vec3 p, vec3 d) {
    float s = sphereExit(p, d);
    return s < 0.0 ? -1.0 : s;
}
)";
const char* kPlaneExitApplied = R"(float planeExitApplied(vec3 p, vec3 d, vec4 plane) {
    float s = planeExit(p, d, plane);
    return s < 0.0 ? -1.0 : s;
}
)";

FunctionSuite suite(const char* task, const std::string& signature, const char* function = "",
                    const char* adapter = "") {
    FunctionSuite s;
    s.lab = "04-diamond", s.task = task, s.signature = signature, s.function = function, s.adapter = adapter;
    return s;
}

const bool registered = [] {
    registerFunctionSuite(suite("L4.1", "vec3 refractLecture(vec3 v, vec3 n, float ratio)"));
    registerFunctionSuite(suite("L4.2", "float sphereExitApplied(vec3 p, vec3 d)", "sphereExit", kSphereExitApplied));
    registerFunctionSuite(
        suite("L4.3", "float planeExitApplied(vec3 p, vec3 d, vec4 plane)", "planeExit", kPlaneExitApplied));
    registerFunctionSuite(suite("L4.4", "vec3 reflectInside(vec3 d, vec3 n)"));
    registerFunctionSuite(suite("L4.5", "float schlick(float c, float ratio)"));
    registerFunctionSuite(suite("L4.6", "vec4 fresnelMix(vec4 stone, vec4 mirror, float reflected)"));
    registerFunctionSuite(suite("L4.7", "float fresnelExact(float c, float ratio)"));
    registerFunctionSuite(suite("L4.8", "float diamondIndex(float lambda)"));
    return true;
}();

}  // namespace
}  // namespace texmap
