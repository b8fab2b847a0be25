// Lab 4's function tests as the student sees them: the signatures, and how
// the refraction and the exits are tested as the lab uses them. Cases and
// expected values: autograder/reference/, or the recorded visible cases.
#include "autograder/functions.h"
#include "autograder/suites/checks.h"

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

using checks::close;
using checks::vec3At;
using checks::vec3Of;

// Snell's law for v' = refractLecture(v, n, ratio), where a ray goes on: v'
// through the surface, in the plane of v and n, with sin(theta') = ratio
// sin(theta), and unit.
std::vector<OutputCheck> snellsLaw() {
    auto sine = [](glm::dvec3 a, glm::dvec3 n) { return glm::length(glm::cross(glm::normalize(a), n)); };
    return {{"your v' does not go through the surface: it stays on v's side", "",
             [](const std::vector<Value>& in, const std::vector<double>& out) {
                 glm::dvec3 n = vec3Of(in[1]);
                 return glm::dot(vec3At(out), n) * glm::dot(vec3Of(in[0]), n) <= 1e-9;
             }},
            {"your v' and v do not keep Snell's law for this ratio (sin(theta') = ratio sin(theta))", "",
             [sine](const std::vector<Value>& in, const std::vector<double>& out) {
                 glm::dvec3 n = glm::normalize(vec3Of(in[1])), vp = vec3At(out);
                 return glm::length(vp) > 0 && close(sine(vp, n), in[2].v[0] * sine(vec3Of(in[0]), n));
             }},
            checks::inThePlaneOfTheFirstTwoInputs("your v' is not in the plane of v and n"),
            checks::unitLength("your v' is not unit length")};
}

// The law of the mirror inside, for r = reflectInside(d, n).
std::vector<OutputCheck> mirrorLaw() {
    return {checks::inThePlaneOfTheFirstTwoInputs("your r is not in the plane of d and n"),
            {"your r does not leave the surface at the angle d meets it", "",
             [](const std::vector<Value>& in, const std::vector<double>& out) {
                 glm::dvec3 d = glm::normalize(vec3Of(in[0])), n = glm::normalize(vec3Of(in[1])), r = vec3At(out);
                 return glm::length(r) > 0 && close(glm::dot(glm::normalize(r), n), -glm::dot(d, n));
             }},
            {"your r is not as long as d", "", [](const std::vector<Value>& in, const std::vector<double>& out) {
                 return close(glm::length(vec3At(out)), glm::length(vec3Of(in[0])));
             }}};
}

// Where a ray's exit s >= 0 puts it: on the surface it leaves through.
OutputCheck onTheSurface(const char* surface, std::function<double(const std::vector<Value>&, glm::dvec3)> off) {
    std::string where = std::string("the point p + s d for your s is ");
    return {where + "not on the " + surface,
            where + "on the " + surface + ", but not where the ray crosses it from inside to outside",
            [off](const std::vector<Value>& in, const std::vector<double>& out) {
                glm::dvec3 p = vec3Of(in[0]), d = vec3Of(in[1]);
                double scale = std::max({1.0, glm::length(p), out[0] * glm::length(d)});
                return out[0] >= 0 && std::abs(off(in, p + out[0] * d)) <= 1e-4 * scale;
            }};
}

const OutputCheck kShare{
    "your share is outside [0, 1], and a share of the light never is", "",
    [](const std::vector<Value>&, const std::vector<double>& out) { return out[0] >= -1e-6 && out[0] <= 1 + 1e-6; }};

// Which side of the interface the light is on, from the input `ratio`
// (n_from / n_to) at position `at`.
std::vector<CaseCondition> sidesOfTheInterface(size_t at) {
    return {{"ratio is above 1, the light inside the denser medium",
             [at](const std::vector<Value>& in) { return in[at].v[0] > 1; }},
            {"ratio is below 1, the light entering the denser medium",
             [at](const std::vector<Value>& in) { return in[at].v[0] < 1; }}};
}

FunctionSuite suite(const char* task, const std::string& signature, const char* function = "",
                    const char* adapter = "") {
    FunctionSuite s;
    s.lab = "04-diamond", s.task = task, s.signature = signature, s.function = function, s.adapter = adapter;
    return s;
}

const bool registered = [] {
    FunctionSuite refract = suite("L4.1", "vec3 refractLecture(vec3 v, vec3 n, float ratio)");
    refract.checks = snellsLaw();
    auto vDotN = [](const std::vector<Value>& in) { return glm::dot(vec3Of(in[0]), vec3Of(in[1])); };
    refract.conditions = {
        {"v is on the side n points away from (n . v < 0)",
         [=](const std::vector<Value>& in) { return vDotN(in) < 0; }},
        {"v is on the side n points to (n . v > 0)", [=](const std::vector<Value>& in) { return vDotN(in) > 0; }}};
    for (CaseCondition& side : sidesOfTheInterface(2)) refract.conditions.push_back(std::move(side));
    registerFunctionSuite(refract);
    FunctionSuite sphere = suite("L4.2", "float sphereExitApplied(vec3 p, vec3 d)", "sphereExit", kSphereExitApplied);
    sphere.checks = {
        onTheSurface("sphere", [](const std::vector<Value>&, glm::dvec3 x) { return glm::length(x) - 1; })};
    registerFunctionSuite(sphere);
    FunctionSuite plane =
        suite("L4.3", "float planeExitApplied(vec3 p, vec3 d, vec4 plane)", "planeExit", kPlaneExitApplied);
    plane.checks = {onTheSurface("plane", [](const std::vector<Value>& in, glm::dvec3 x) {
        return glm::dot(glm::dvec3(in[2].v[0], in[2].v[1], in[2].v[2]), x) - in[2].v[3];
    })};
    registerFunctionSuite(plane);
    FunctionSuite inside = suite("L4.4", "vec3 reflectInside(vec3 d, vec3 n)");
    inside.checks = mirrorLaw();
    registerFunctionSuite(inside);
    FunctionSuite approximate = suite("L4.5", "float schlick(float c, float ratio)");
    approximate.checks = {kShare};
    approximate.conditions = sidesOfTheInterface(1);
    registerFunctionSuite(approximate);
    FunctionSuite mix = suite("L4.6", "vec4 fresnelMix(vec4 stone, vec4 mirror, float reflected)");
    mix.checks = {{"your colour is not between the stone's and the mirror's in every channel", "",
                   [](const std::vector<Value>& in, const std::vector<double>& out) {
                       for (size_t k = 0; k < 4; ++k)
                           if (out[k] < std::min(in[0].v[k], in[1].v[k]) - 1e-6 ||
                               out[k] > std::max(in[0].v[k], in[1].v[k]) + 1e-6)
                               return false;
                       return true;
                   }}};
    registerFunctionSuite(mix);
    FunctionSuite exact = suite("L4.7", "float fresnelExact(float c, float ratio)");
    exact.checks = {kShare};
    exact.conditions = sidesOfTheInterface(1);
    registerFunctionSuite(exact);
    registerFunctionSuite(suite("L4.8", "float diamondIndex(float lambda)"));
    return true;
}();

}  // namespace
}  // namespace texmap
