// Lab 2's function test cases. The expected values come from the lecture's
// definitions in double precision: the texture matrix flips t, the first
// try uses x and y, and latitude-longitude follows framework/mesh.cpp.
#include <algorithm>
#include <cmath>

#include "autograder/functions.h"
#include "autograder/reference/sampling.h"

namespace texmap {
namespace {

const double kPi = 3.14159265358979323846;

std::vector<FunctionCase> uprightCases() {
    std::vector<FunctionCase> out;
    for (float s : {0.0f, 0.25f, 1.0f, -0.5f})
        for (float t : {0.0f, 0.1f, 0.5f, 1.0f, 2.0f}) {
            FunctionCase c;
            c.in = {glm::vec2(s, t)};
            c.expected = {glm::dvec2(s, 1.0 - double(t))};
            c.tolerance = 1e-6;
            c.call = format("(uprightTextureMatrix() * vec3(%g, %g, 1)).xy", s, t);
            c.group = s >= 0 && s <= 1 && t >= 0 && t <= 1 ? "corners and inside" : "outside the square";
            out.push_back(std::move(c));
        }
    return out;
}

// Points on and near the unit sphere, with the stiff ones: exact poles,
// points a hair off the seam on either side, and the centre.
std::vector<glm::vec3> spherePoints() {
    std::vector<glm::vec3> p;
    for (int i = 0; i <= 8; ++i)
        for (int j = 0; j < 16; ++j) {
            double theta = kPi * i / 8, phi = 2 * kPi * (j + 0.37) / 16;
            // 0.97: interpolated points lie a little inside the sphere.
            double r = (i + j) % 2 ? 1.0 : 0.97;
            p.push_back(glm::vec3(float(r * std::sin(theta) * std::sin(phi)), float(r * std::cos(theta)),
                                  float(r * std::sin(theta) * std::cos(phi))));
        }
    for (glm::vec3 q : {glm::vec3(0, 1, 0), glm::vec3(0, -1, 0), glm::vec3(0, 0.5f, 0), glm::vec3(1e-9f, 0, 1),
                        glm::vec3(-1e-9f, 0, 1), glm::vec3(-1e-4f, 0.3f, 0.95f), glm::vec3(0, 0, -1),
                        glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0), glm::vec3(0, 1.0000001f, 0)})
        p.push_back(q);
    return p;
}

std::string sphereGroup(glm::vec3 p) {
    if (p == glm::vec3(0)) return "the centre";
    if (p.x == 0 && p.z == 0) return "on the axis (poles)";
    if (std::fabs(p.x) < 1e-3f && p.z > 0) return "beside the seam";
    return "ordinary points";
}

std::vector<FunctionCase> xyCases() {
    std::vector<FunctionCase> out;
    for (glm::vec3 p : spherePoints()) {
        FunctionCase c;
        c.in = {p};
        c.expected = {glm::dvec2(p.x, p.y)};
        c.call = format("sphereTexCoordsXY(vec3(%.7g, %.7g, %.7g))", p.x, p.y, p.z);
        c.group = sphereGroup(p);
        out.push_back(std::move(c));
    }
    return out;
}

std::vector<FunctionCase> latLongCases() {
    std::vector<FunctionCase> out;
    std::vector<glm::vec3> points = spherePoints();
    points.push_back(glm::vec3(0));
    for (glm::vec3 p : points) {
        FunctionCase c;
        c.in = {p};
        glm::dvec3 d(p);
        double len = glm::length(d);
        double u = 0, v = 0.5;
        if (len > 0) {
            d /= len;
            if (d.x != 0 || d.z != 0) u = std::atan2(d.x, d.z) / (2 * kPi);
            if (u < 0) u += 1;
            v = std::acos(std::clamp(d.y, -1.0, 1.0)) / kPi;
        }
        c.tolerance = 2e-6;
        c.expected = {glm::dvec2(u, v)};
        c.call = format("sphereTexCoordsLatLong(vec3(%.7g, %.7g, %.7g))", p.x, p.y, p.z);
        c.group = sphereGroup(p);
        out.push_back(std::move(c));
    }
    return out;
}

std::vector<FunctionCase> lookupCases() {
    std::vector<FunctionCase> out;
    sampling::CodeTexture t{8, 8, glm::dvec4(0)};
    for (float s : {0.01f, 0.2f, 0.5f, 0.97f, 1.3f, -0.3f})
        for (float tt : {0.02f, 0.4f, 0.99f, 2.6f}) {
            FunctionCase c;
            c.in = {0, glm::vec2(s, tt)};
            c.expected = {sampling::nearest(t, {s, tt}, 0, {codes::kRepeat, codes::kRepeat})};
            c.tolerance = 1e-6;
            c.call = format("lookupFace(tex, vec2(%g, %g))", s, tt);
            c.group = s >= 0 && s <= 1 && tt >= 0 && tt <= 1 ? "inside [0, 1]" : "outside [0, 1] (REPEAT)";
            out.push_back(std::move(c));
        }
    // The same texture clamped to its edge (sampler 1): the wrap mode, not
    // the lookup, decides what a coordinate past the edge reads.
    for (float s : {1.3f, -0.3f, 0.5f})
        for (float tt : {2.6f, -0.7f}) {
            FunctionCase c;
            c.in = {1, glm::vec2(s, tt)};
            c.expected = {sampling::nearest(t, {s, tt}, 0, {codes::kClampToEdge, codes::kClampToEdge})};
            c.tolerance = 1e-6;
            c.call = format("lookupFace(texClampedToEdge, vec2(%g, %g))", s, tt);
            c.group = "outside [0, 1] (CLAMP_TO_EDGE)";
            out.push_back(std::move(c));
        }
    return out;
}

const bool registered = [] {
    registerCaseGenerator("02-faces", "L2.1", lookupCases);
    registerCaseGenerator("02-faces", "L2.2", uprightCases);
    registerCaseGenerator("02-faces", "L2.3", xyCases);
    registerCaseGenerator("02-faces", "L2.4", latLongCases);
    return true;
}();

}  // namespace
}  // namespace texmap
