// Lab 2's function tests. The expected values come from the lecture's
// definitions in double precision: the texture matrix flips t, the first
// try uses x and y, and latitude-longitude follows framework/mesh.cpp.
#include <cmath>
#include <cstdio>

#include "filters_reference.h"
#include "functions.h"
#include "procedural.h"
#include "texture.h"

namespace texmap {
namespace {

const double kPi = 3.14159265358979323846;

std::vector<FunctionCase> uprightCases() {
    std::vector<FunctionCase> out;
    for (float s : {0.0f, 0.25f, 1.0f, -0.5f})
        for (float t : {0.0f, 0.1f, 0.5f, 1.0f, 2.0f}) {
            FunctionCase c;
            c.in0 = glm::vec4(s, t, 0, 0);
            c.expected = glm::dvec4(s, 1.0 - double(t), 1, 1);
            c.tolerance = 1e-6;
            c.call = format("(uprightTextureMatrix() * vec3(%g, %g, 1)).xyz", s, t);
            out.push_back(c);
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

std::vector<FunctionCase> xyCases() {
    std::vector<FunctionCase> out;
    for (glm::vec3 p : spherePoints()) {
        FunctionCase c;
        c.in0 = glm::vec4(p, 0);
        c.expected = glm::dvec4(p.x, p.y, 0, 1);
        c.call = format("sphereTexCoordsXY(vec3(%.7g, %.7g, %.7g))", p.x, p.y, p.z);
        out.push_back(c);
    }
    return out;
}

std::vector<FunctionCase> latLongCases() {
    std::vector<FunctionCase> out;
    std::vector<glm::vec3> points = spherePoints();
    points.push_back(glm::vec3(0));
    for (glm::vec3 p : points) {
        FunctionCase c;
        c.in0 = glm::vec4(p, 0);
        glm::dvec3 d(p);
        double len = glm::length(d);
        double u = 0, v = 0.5;
        if (len > 0) {
            d /= len;
            if (d.x != 0 || d.z != 0) u = std::atan2(d.x, d.z) / (2 * kPi);
            if (u < 0) u += 1;
            v = std::acos(std::clamp(d.y, -1.0, 1.0)) / kPi;
        }
        c.expected = glm::dvec4(u, v, 0, 1);
        c.tolerance = 2e-6;
        // Just left of the seam, u is 1 - tiny in exact arithmetic; in float
        // it may round to 1, which a correct answer turns into 0.
        if (u > 1 - 1e-6) c.expected.x = 0, c.tolerance = 1.0 - u + 2e-6;
        c.call = format("sphereTexCoordsLatLong(vec3(%.7g, %.7g, %.7g))", p.x, p.y, p.z);
        out.push_back(c);
    }
    return out;
}

std::vector<FunctionCase> lookupCases() {
    std::vector<FunctionCase> out;
    reference::CodeTexture t{8, 8, glm::dvec4(0)};
    for (float s : {0.01f, 0.2f, 0.5f, 0.97f, 1.3f, -0.3f})
        for (float tt : {0.02f, 0.4f, 0.99f, 2.6f}) {
            FunctionCase c;
            c.in0 = glm::vec4(s, tt, 0, 0);
            c.expected = reference::nearest(t, {s, tt}, 0, {reference::kRepeat, reference::kRepeat});
            c.tolerance = 1e-6;
            c.call = format("lookupFace(tex, vec2(%g, %g))", s, tt);
            out.push_back(c);
        }
    return out;
}

std::shared_ptr<void> bindLookupTexture(Program& probe) {
    Sampler s;
    s.minFilter = s.magFilter = GL_NEAREST;
    auto t = std::make_shared<Texture>(createTexture(makeTexelCodeLevels(8, 8)[0], ImageRows::AsStored, s));
    probe.setIfActive("code8x8", 0);
    return t;
}

std::string show2(const glm::dvec4& v) { return showNumbers(v, 2); }
std::string show3(const glm::dvec4& v) { return showNumbers(v, 3); }
std::string show4(const glm::dvec4& v) { return showNumbers(v, 4); }

const bool registered = [] {
    registerFunctionSuite({"02-faces", "lookupFace", 4, lookupCases, bindLookupTexture, show4});
    registerFunctionSuite({"02-faces", "uprightTextureMatrix", 3, uprightCases, nullptr, show3});
    registerFunctionSuite({"02-faces", "sphereTexCoordsXY", 2, xyCases, nullptr, show2});
    registerFunctionSuite({"02-faces", "sphereTexCoordsLatLong", 2, latLongCases, nullptr, show2});
    return true;
}();

}  // namespace
}  // namespace texmap
