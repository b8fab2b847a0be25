// Lab 4's function test cases. Expected values follow the lecture's section
// 1.4 in double precision from the float inputs the GPU receives: u, u' and
// s', the sphere's far root, a plane's exit, Schlick, the Fresnel equations
// for unpolarized light and Peter's dispersion formula for diamond.
#include <algorithm>
#include <cmath>

#include "autograder/functions.h"
#include "autograder/reference/diamond_reference.h"
#include "autograder/reference/rounding.h"
#include "framework/error.h"

namespace texmap {
namespace {

using glm::dvec3;
using glm::vec3;
using glm::vec4;

std::string show(vec3 v) {
    return format("vec3(%.7g, %.7g, %.7g)", v.x, v.y, v.z);
}
vec3 unit(double x, double y, double z) {
    return vec3(glm::normalize(dvec3(x, y, z)));
}

// The lecture's refraction, flipped to v's side; zero past the critical angle.
dvec3 refracted(dvec3 v, dvec3 n, double ratio, double* cos2 = nullptr) {
    if (glm::dot(v, n) < 0) n = -n;
    dvec3 u = v - glm::dot(v, n) * n, up = -ratio * u;
    double k = 1 - glm::dot(up, up);
    if (cos2) *cos2 = k;
    return k < 0 ? dvec3(0) : up - std::sqrt(k) * n;
}

std::vector<FunctionCase> refractCases() {
    std::vector<FunctionCase> out;
    auto add = [&](vec3 v, vec3 n, float ratio, const char* group) {
        double k = 0;
        dvec3 want = refracted(dvec3(v), dvec3(n), double(ratio), &k);
        // A case in the wrong group would charge a mistake twice, with the wrong hint.
        const std::string g = group;
        if ((g == "past the critical angle") != (k < 0) || (k >= 0 && k < 1e-4))
            throw Error("reference/04-diamond.cpp: refractLecture case " + show(v) + " is not " + g);
        FunctionCase c;
        c.in = {v, n, ratio};
        c.expected = {want};
        // u' carries the rounding of u times ratio; near the critical angle
        // sqrt(k) magnifies that of k by 1 / (2 sqrt(k)).
        // Forms that start from dot(v, n) (the cosine form) also carry |v|^2's
        // rounding, times ratio^2 / (2 sqrt(k)).
        c.tolerance = 2 * kBuiltin * std::max(1.0, double(ratio)) * (1 + (k > 0 ? 0.05 / std::sqrt(k) : 0)) +
                      (k > 0 ? 2e-7 * double(ratio) * double(ratio) / std::sqrt(k) : 0);
        c.call = "refractLecture(" + show(v) + ", " + show(n) + format(", %.7g)", ratio);
        c.group = group;
        out.push_back(std::move(c));
    };
    const float in = 1 / 2.4f, outward = 2.4f;
    // Into the stone from air: v towards the eye, n the outward normal.
    for (vec3 n : {vec3(0, 0, 1), unit(0.3, 0.4, 0.87), unit(-1, 0.2, 0.1)})
        for (vec3 v : {unit(0, 0.2, 1), unit(0.5, 0.5, 0.7), unit(-0.3, 0.1, 0.9), unit(0.9, -0.2, 0.4)})
            if (glm::dot(v, n) > 0.1f) add(v, n, in, "entering at ordinary angles");
    add(unit(0.2, 0.9, 0.1), unit(0, 1, 0), in, "entering at ordinary angles");
    // Leaving: v is -d inside, n the outward normal (on the far side from v).
    add(unit(0.1, 0, -1), vec3(0, 0, 1), outward, "leaving inside the critical angle");
    add(unit(0.3, -0.2, -1), vec3(0, 0, 1), outward, "leaving inside the critical angle");
    add(unit(0, 0.1, -0.9), unit(0, 0.2, 1), outward, "leaving inside the critical angle");
    add(unit(0.39, 0, -0.92), vec3(0, 0, 1), outward, "leaving inside the critical angle");  // 22.97 degrees
    add(unit(0.5, 0, -1), vec3(0, 0, 1), outward, "past the critical angle");                // 26.6 degrees
    add(unit(0.6, 0.6, -0.5), vec3(0, 0, 1), outward, "past the critical angle");
    add(unit(1, 0, -0.1), vec3(0, 0, 1), outward, "past the critical angle");
    add(unit(0.43, 0, -0.9), vec3(0, 0, 1), outward, "past the critical angle");  // just past: 25.5 degrees
    // Normal incidence: u = 0, so a normalized u is NaN; v' = -n.
    add(vec3(0, 0, 1), vec3(0, 0, 1), in, "normal incidence (v = n)");
    add(unit(0.3, 0.4, 0.87), unit(0.3, 0.4, 0.87), in, "normal incidence (v = n)");
    add(vec3(0, 0, -1), vec3(0, 0, 1), outward, "normal incidence (v = n)");  // leaving head-on
    // Grazing: v in the surface, sin(theta) = 1.
    // Not dot(v, n) = 0 exactly: which side v is on is a tie there (faceforward flips at 0).
    add(unit(1, 0, 1e-6), vec3(0, 0, 1), in, "grazing incidence");
    add(unit(0.6, 0.8, 1e-4), vec3(0, 0, 1), in, "grazing incidence");
    add(unit(0, 1, 0.02), vec3(0, 0, 1), in, "grazing incidence");
    // Index 1: the straight ray, v' = -v.
    add(unit(0.5, 0.5, 0.7), vec3(0, 0, 1), 1, "index 1: the straight ray");
    add(unit(0.9, 0.1, 0.2), unit(0.1, 0.2, 0.97), 1, "index 1: the straight ray");
    add(unit(-0.2, 0.3, -0.9), vec3(0, 0, 1), 1, "index 1: the straight ray");
    // The normal given on the other side of the surface from v.
    add(unit(0.3, 0.2, 0.9), vec3(0, 0, -1), in, "the normal on the other side");
    add(unit(0.2, -0.1, -1), vec3(0, 0, 1), outward, "the normal on the other side");
    add(unit(0.5, 0.5, 0.7), unit(-0.3, -0.4, -0.87), in, "the normal on the other side");
    // Very small and very large ratios.
    add(unit(0.6, 0, 0.8), vec3(0, 0, 1), 0.01f, "very large and very small ratios");
    add(unit(0.6, 0, 0.8), vec3(0, 0, 1), 0.999f, "very large and very small ratios");
    add(unit(0.005, 0, -1), vec3(0, 0, 1), 100, "very large and very small ratios");
    add(unit(0.02, 0, -1), vec3(0, 0, 1), 100, "past the critical angle");
    // On the way in, into a stone less dense than what is around it (the
    // 0.75 bubble): v and n on the same side, no ray gets through.
    add(unit(0.9, 0, 0.4), vec3(0, 0, 1), 1 / 0.75f, "past the critical angle");
    add(unit(-0.2, 0.8, 0.3), unit(0.1, 0.2, 0.97), 1 / 0.75f, "past the critical angle");
    // Exactly at the critical angle in floats: u' = (-1, 0, 0), so 1 - |u'|^2
    // is 0 in the lecture's form, while a form through dot(v, n) lands a hair
    // either side. The grazing ray and "no ray" are both right; NaN is not.
    FunctionCase critical;
    critical.in = {vec3(0.5f, 0, -0.8660254f), vec3(0, 0, 1), 2.0f};
    critical.expected = {dvec3(-1, 0, 0)};
    critical.alsoRight = {{dvec3(0)}};
    critical.tolerance = 1e-3;  // the grazing ray's z: the square root of a rounding error near 0
    critical.call = "refractLecture(" + show(vec3(0.5f, 0, -0.8660254f)) + ", " + show(vec3(0, 0, 1)) + ", 2)";
    critical.group = "exactly at the critical angle";
    out.push_back(std::move(critical));
    return out;
}

std::vector<FunctionCase> sphereCases() {
    std::vector<FunctionCase> out;
    auto add = [&](vec3 p, vec3 d, const char* group) {
        dvec3 P(p), D(d);
        double a = glm::dot(D, D), b = glm::dot(P, D), c = glm::dot(P, P) - 1, disc = b * b - a * c;
        double want = disc < 0 ? -1 : (std::sqrt(disc) - b) / a;
        FunctionCase c0;
        c0.in = {p, d};
        c0.expected = {want};
        // The inputs' own rounding moves the root by about 1e-7 relative,
        // more where the line nearly grazes (the root's slope is 1/sqrt(disc)).
        c0.tolerance = want < 0 ? 0 : 2 * kBuiltin * std::max(1.0, want) + 2e-7 / std::sqrt(std::max(disc / a, 1e-10));
        c0.call = "sphereExit(" + show(p) + ", " + show(d) + ")";
        c0.group = group;
        out.push_back(std::move(c0));
    };
    add(vec3(0), vec3(0, 0, -1), "from inside");
    add(vec3(0.2f, -0.1f, 0.3f), unit(0.3, 0.5, -0.8), "from inside");
    add(vec3(-0.5f, 0.5f, 0), unit(1, 0, 0), "from inside");
    add(vec3(0.1f, 0.1f, 0.1f), unit(-0.6, 0.7, 0.4), "from inside");
    add(vec3(0, 0.9f, 0), unit(0.1, 1, 0), "from inside");
    // On the surface (a mesh point: a little under 1) heading in: the chord.
    add(vec3(0, 0, 1), vec3(0, 0, -1), "from the surface, heading in");
    add(unit(0.3, 0.4, 0.87), unit(-0.2, -0.3, -0.93), "from the surface, heading in");
    add(unit(0.6, 0.8, 0) * 0.998f, unit(-0.5, 0.1, -0.1), "from the surface, heading in");
    add(unit(-0.1, 0.2, 0.97) * 0.995f, unit(0.5, -0.2, -0.84), "from the surface, heading in");
    // A little over 1, as the contract allows: the near root is just ahead
    // of p, the exit still across the sphere.
    add(unit(0.3, 0.4, 0.87) * 1.0005f, unit(-0.2, -0.3, -0.93), "from the surface, heading in");
    add(unit(-0.7, 0.1, -0.7) * 1.002f, unit(0.6, 0.1, 0.8), "from the surface, heading in");
    // d not unit: s scales with 1 / |d|.
    add(vec3(0), vec3(0, 0, -2.5f), "d not unit");
    add(vec3(0.2f, -0.1f, 0.3f), vec3(0.03f, 0.05f, -0.08f), "d not unit");
    add(vec3(0, 0, 1), vec3(0, 0, -40), "d not unit");
    // On the surface heading out: the far root is the point itself, s near 0.
    add(vec3(0, 0, 1), vec3(0, 0, 1), "leaving at once");
    add(unit(0.3, 0.4, 0.87) * 0.999f, unit(0.3, 0.4, 0.87), "leaving at once");
    add(unit(0.6, 0.8, 0) * 0.998f, unit(0.6, 0.7, 0.3), "leaving at once");
    // A hair outside heading out: it has already left (its crossing is at
    // s = -0.0005). 0 and a miss are right, a point further along is not.
    {
        vec3 p = unit(0.3, 0.4, 0.87) * 1.0005f, d = unit(0.3, 0.4, 0.87);
        FunctionCase c;
        c.in = {p, d};
        c.expected = {0.0};
        c.alsoRight = {{-1.0}};
        c.tolerance = 1e-3;  // "about 0": a hair either side
        c.call = "sphereExit(" + show(p) + ", " + show(d) + ")";
        c.group = "leaving at once";
        out.push_back(std::move(c));
    }
    // The line misses: no real root, -1 and never NaN.
    add(vec3(2, 0, 0), vec3(0, 1, 0), "the line misses");
    add(vec3(0, 3, 0), vec3(1, 0, 0), "the line misses");
    add(vec3(1.01f, 0, 0), vec3(0, 0, 1), "the line misses");
    // Nearly tangent: disc small, the root sensitive.
    add(vec3(0.999f, 0, -0.5f), vec3(0, 0, 1), "grazing chords");
    add(vec3(0, 0.99f, 0), vec3(1, 0, 0), "grazing chords");
    return out;
}

std::vector<FunctionCase> planeCases() {
    std::vector<FunctionCase> out;
    auto add = [&](vec3 p, vec3 d, vec4 plane, const char* group) {
        dvec3 P(p), D(d), N(plane.x, plane.y, plane.z);
        double towards = glm::dot(N, D);
        double want = towards <= 0 ? -1 : std::max((double(plane.w) - glm::dot(N, P)) / towards, 0.0);
        FunctionCase c;
        c.in = {p, d, plane};
        c.expected = {want};
        c.tolerance = want < 0 ? 0 : 2 * kBuiltin * std::max(1.0, want) * std::max(1.0, 1 / towards);
        c.call = "planeExit(" + show(p) + ", " + show(d) +
                 format(", vec4(%.7g, %.7g, %.7g, %.7g))", plane.x, plane.y, plane.z, plane.w);
        c.group = group;
        out.push_back(std::move(c));
    };
    const vec4 top(0, 1, 0, 0.33f), slanted(unit(0.5, -0.6, 0.2), 0.7f), side(1, 0, 0, 1);
    add(vec3(0), vec3(0, 1, 0), top, "heading out");
    add(vec3(0.2f, -0.1f, 0.3f), unit(0.3, 0.8, -0.1), top, "heading out");
    add(vec3(0), unit(0.5, -0.6, 0.2), slanted, "heading out");
    add(vec3(0.1f, 0.1f, -0.2f), unit(0.8, -0.2, 0.5), slanted, "heading out");
    add(vec3(-0.5f, 0, 0), vec3(0.25f, 0, 0), side, "heading out");  // d not unit: s = 6
    add(vec3(0.3f, 0.2f, 0), unit(1, 0.9, 0), side, "heading out");
    // Leaving at a grazing slant: dot(n, d) far below any epsilon a guard might pick.
    add(vec3(0), unit(1, 1e-4, 0), top, "heading out");  // s = 3300
    add(vec3(0.1f, 0, 0), unit(1, 0.01, 0.3), top, "heading out");
    add(vec3(0), vec3(0, -1, 0), top, "heading in or parallel");
    add(vec3(0.2f, 0, 0), unit(-0.5, 0.6, -0.2), slanted, "heading in or parallel");
    add(vec3(0), vec3(1, 0, 0), top, "heading in or parallel");  // parallel: dot(n, d) = 0
    add(vec3(0.5f, 0, 0), vec3(0, 0, 1), side, "heading in or parallel");
    // On the plane (the point a ray just reflected at): 0, never below.
    add(vec3(0.1f, 0.33f, -0.2f), unit(0.1, 0.5, 0.2), top, "on the plane");
    add(vec3(1, 0.2f, 0.4f), unit(0.3, 0, 1), side, "on the plane");
    add(vec3(1.0000001f, 0, 0), vec3(1, 0, 0), side, "on the plane");  // just outside: still 0
    return out;
}

std::vector<FunctionCase> reflectCases() {
    std::vector<FunctionCase> out;
    auto add = [&](vec3 d, vec3 n, const char* group) {
        dvec3 D(d), N(n);
        FunctionCase c;
        c.in = {d, n};
        c.expected = {D - 2 * glm::dot(D, N) * N};
        c.tolerance = kBuiltin;
        c.call = "reflectInside(" + show(d) + ", " + show(n) + ")";
        c.group = group;
        out.push_back(std::move(c));
    };
    for (vec3 n : {vec3(0, 0, 1), unit(0.3, 0.4, 0.87), unit(-1, 0.2, 0.1)})
        for (vec3 d : {unit(0.5, 0, 1), unit(0.2, 0.9, 0.4), unit(-0.3, 0.1, 0.9)})
            add(d, n, glm::dot(d, n) > 0 ? "heading into the surface" : "the normal facing the ray");
    add(vec3(0, 0, 1), vec3(0, 0, 1), "heading into the surface");  // head-on: back the way it came
    add(vec3(1, 0, 0), vec3(0, 0, 1), "heading into the surface");  // along the surface: unchanged
    add(unit(0.3, 0, -1), vec3(0, 0, 1), "the normal facing the ray");
    return out;
}

// Schlick's approximation at the angle on the less dense side: from the
// dense side (ratio > 1) that is the refracted angle, and past the critical
// angle all is reflected. c a rounding step outside [0, 1] counts as the end.
double schlickOf(double c, double ratio) {
    c = std::clamp(c, 0.0, 1.0);
    double r0 = (1 - ratio) / (1 + ratio);
    if (ratio > 1) {
        double sin2 = ratio * ratio * (1 - c * c);
        if (sin2 >= 1) return 1;
        c = std::sqrt(1 - sin2);
    }
    return r0 * r0 + (1 - r0 * r0) * std::pow(1 - c, 5);
}

// Near the critical angle c' = sqrt(1 - sin^2) magnifies rounding.
double nearCritical(float c, float ratio) {
    double sin2 = double(ratio) * ratio * (1 - double(c) * c);
    return ratio > 1 && sin2 < 1 ? 1 + 0.1 / std::sqrt(1 - sin2) : 1;
}

std::vector<FunctionCase> schlickCases() {
    std::vector<FunctionCase> out;
    auto add = [&](float c, float ratio, const char* group) {
        FunctionCase k;
        k.in = {c, ratio};
        k.expected = {schlickOf(c, ratio)};
        k.tolerance = kBuiltin * nearCritical(c, ratio);
        k.call = format("schlick(%.7g, %.7g)", c, ratio);
        k.group = group;
        out.push_back(std::move(k));
    };
    for (float c : {0.9f, 0.7f, 0.5f, 0.3f, 0.1f}) add(c, 1 / 2.4f, "ordinary angles");
    add(0.6f, 1 / 1.5f, "ordinary angles");
    // Leaving the stone and inside the 0.75 bubble: the angle outside counts.
    add(0.98f, 2.4f, "from the dense side");
    add(0.95f, 2.4f, "from the dense side");
    add(0.9f, 1 / 0.75f, "from the dense side");
    add(0.6691306f, 1 / 0.75f, "from the dense side");  // 48 degrees: 0.50, not the incident angle's 0.024
    add(0.5f, 2.4f, "from the dense side");             // past the critical angle: 1
    add(0.6f, 1 / 0.75f, "from the dense side");
    add(1, 1 / 2.4f, "head-on (c = 1): R0");
    add(1, 1 / 1.33f, "head-on (c = 1): R0");
    add(1, 2.4f, "head-on (c = 1): R0");
    add(0, 1 / 2.4f, "grazing (c = 0): 1");
    add(0, 1 / 1.5f, "grazing (c = 0): 1");
    add(0.5f, 1, "index 1");
    add(1, 1, "index 1");
    // dot(n, v) of unit vectors lands a step past the ends.
    add(1.0000001f, 1 / 2.4f, "c a rounding step outside [0, 1]");
    add(-1e-7f, 1 / 2.4f, "c a rounding step outside [0, 1]");
    add(1.0000001f, 2.4f, "c a rounding step outside [0, 1]");
    return out;
}

std::vector<FunctionCase> mixCases() {
    std::vector<FunctionCase> out;
    auto add = [&](vec4 stone, vec4 mirror, float r, const char* group) {
        FunctionCase c;
        c.in = {stone, mirror, r};
        c.expected = {glm::dvec4(stone) * (1.0 - r) + glm::dvec4(mirror) * double(r)};
        c.tolerance = kBuiltin;
        c.call = format("fresnelMix(vec4(%g, %g, %g, %g), vec4(%g, %g, %g, %g), %g)", stone.x, stone.y, stone.z,
                        stone.w, mirror.x, mirror.y, mirror.z, mirror.w, r);
        c.group = group;
        out.push_back(std::move(c));
    };
    const vec4 stone(0.8f, 0.4f, 0.1f, 1), mirror(0.1f, 0.3f, 0.9f, 1);
    for (float r : {0.17f, 0.5f, 0.25f, 0.9f}) add(stone, mirror, r, "between");
    add(vec4(0.2f, 0.6f, 0.3f, 1), vec4(1, 1, 1, 1), 0.04f, "between");
    add(stone, mirror, 0, "all stone, all mirror");
    add(stone, mirror, 1, "all stone, all mirror");
    return out;
}

double fresnelOf(double c, double ratio) {
    if (ratio == 1) return 0;  // no surface, at every angle (the formula is 0 / 0 at grazing)
    c = std::clamp(c, 0.0, 1.0);
    double sin2 = ratio * ratio * (1 - c * c);
    if (sin2 > 1) return 1;
    double ct = std::sqrt(1 - sin2);
    double rs = (ratio * c - ct) / (ratio * c + ct), rp = (c - ratio * ct) / (c + ratio * ct);
    return (rs * rs + rp * rp) / 2;
}

std::vector<FunctionCase> fresnelCases() {
    std::vector<FunctionCase> out;
    auto add = [&](float c, float ratio, const char* group) {
        FunctionCase k;
        k.in = {c, ratio};
        k.expected = {fresnelOf(c, ratio)};
        // Near the critical angle c' = sqrt(1 - sin^2) magnifies rounding.
        double sin2 = double(ratio) * ratio * (1 - double(c) * c);
        k.tolerance = kBuiltin * (sin2 < 1 ? 1 + 0.1 / std::sqrt(1 - sin2) : 1);
        k.call = format("fresnelExact(%.7g, %.7g)", c, ratio);
        k.group = group;
        out.push_back(std::move(k));
    };
    for (float c : {0.95f, 0.8f, 0.6f, 0.4f, 0.2f, 0.05f}) add(c, 1 / 2.4f, "entering");
    add(0.5f, 1 / 1.5f, "entering");
    add(1, 1 / 2.4f, "head-on");
    add(1, 2.4f, "head-on");
    add(0, 1 / 2.4f, "grazing: 1");
    add(0, 1 / 1.5f, "grazing: 1");
    add(0.98f, 2.4f, "leaving inside the critical angle");
    add(0.95f, 2.4f, "leaving inside the critical angle");
    add(0.92f, 2.4f, "leaving inside the critical angle");  // 23.1 degrees, critical 24.6
    add(0.9f, 2.4f, "total internal reflection: 1");
    add(0.5f, 2.4f, "total internal reflection: 1");
    add(0, 2.4f, "total internal reflection: 1");
    add(0, 1, "index 1: no surface");
    add(0.5f, 1, "index 1: no surface");
    add(1.0000001f, 1 / 2.4f, "c a rounding step outside [0, 1]");
    add(-1e-7f, 1 / 2.4f, "c a rounding step outside [0, 1]");
    return out;
}

std::vector<FunctionCase> indexCases() {
    std::vector<FunctionCase> out;
    auto add = [&](float lambda, const char* group) {
        FunctionCase c;
        c.in = {lambda};
        c.expected = {peterIndex(lambda)};
        c.tolerance = 1e-5;
        c.call = format("diamondIndex(%.7g)", lambda);
        c.group = group;
        out.push_back(std::move(c));
    };
    // Fraunhofer's B, C, D, F and G lines, and the three the lab uses.
    for (float l : {0.6867f, 0.6563f, 0.5893f, 0.4861f, 0.4308f}) add(l, "Fraunhofer's lines");
    for (float l : {0.65f, 0.55f, 0.45f, 0.38f, 0.78f}) add(l, "across the visible");
    return out;
}

const bool registered = [] {
    registerCaseGenerator("04-diamond", "L4.1", refractCases);
    registerCaseGenerator("04-diamond", "L4.2", sphereCases);
    registerCaseGenerator("04-diamond", "L4.3", planeCases);
    registerCaseGenerator("04-diamond", "L4.4", reflectCases);
    registerCaseGenerator("04-diamond", "L4.5", schlickCases);
    registerCaseGenerator("04-diamond", "L4.6", mixCases);
    registerCaseGenerator("04-diamond", "L4.7", fresnelCases);
    registerCaseGenerator("04-diamond", "L4.8", indexCases);
    return true;
}();

}  // namespace
}  // namespace texmap
