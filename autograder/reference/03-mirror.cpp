// Lab 3's function test cases. Expected values follow the lecture's section
// 1.3 in double precision, from the float inputs the GPU receives: T R S and
// its inverse built from the parts, r = 2 (n . v) n - v, s = -p'_z / r'_z,
// and the GL bilinear rule for the picture lookup.
#include <algorithm>
#include <cmath>
#include <limits>

#include "autograder/functions.h"
#include "autograder/reference/rounding.h"
#include "autograder/reference/sampling.h"
#include "framework/error.h"

namespace texmap {
namespace {

using glm::dmat4;
using glm::dvec3;
using glm::dvec4;
using glm::vec3;
using glm::vec4;

double maxAbs(dvec4 v) {
    return std::max(std::max(std::fabs(v.x), std::fabs(v.y)), std::max(std::fabs(v.z), std::fabs(v.w)));
}

std::string show(vec3 v) {
    return format("vec3(%.7g, %.7g, %.7g)", v.x, v.y, v.z);
}
std::string show(vec4 v) {
    return format("vec4(%.7g, %.7g, %.7g, %.7g)", v.x, v.y, v.z, v.w);
}

// A picture as the cases hang it: the float values the probe is given.
struct Hung {
    vec3 o, ux, uy;
    float w, h;
    std::string group;
    dmat4 picture2world() const {
        dvec3 x(ux), y(uy), z = glm::cross(x, y);
        dmat4 m(1.0);
        m[0] = dvec4(x * double(w), 0);
        m[1] = dvec4(y * double(h), 0);
        m[2] = dvec4(z, 0);
        m[3] = dvec4(dvec3(o), 1);
        return m;
    }
    // R is orthonormal only to float rounding: the true inverse of the
    // matrix the inputs describe, not of the ideal rotation, is expected.
    dmat4 world2picture() const { return glm::inverse(picture2world()); }
    // How large the terms are that make each entry of the matrix, built
    // from the parts: the normal's entries are differences of products of
    // unit components (up to 1 each, however small the difference), and
    // world2picture's shift is a dot product with o.
    dmat4 termSizes(bool toWorld) const {
        dvec3 x = glm::abs(dvec3(ux)), y = glm::abs(dvec3(uy)), p = glm::abs(dvec3(o)), one(1);
        dmat4 m(0.0);
        if (toWorld) {
            m[0] = dvec4(x * double(w), 0), m[1] = dvec4(y * double(h), 0), m[2] = dvec4(one, 0), m[3] = dvec4(p, 1);
            return m;
        }
        for (int j = 0; j < 3; ++j) m[j] = dvec4(x[j] / w, y[j] / h, 1, 0);
        m[3] = dvec4(glm::dot(x, p) / w, glm::dot(y, p) / h, p.x + p.y + p.z, 1);
        return m;
    }
    std::string args() const {
        return format("vec3(%.7g, %.7g, %.7g), vec3(%.7g, %.7g, %.7g), vec3(%.7g, %.7g, %.7g), %.7g, %.7g", o.x, o.y,
                      o.z, ux.x, ux.y, ux.z, uy.x, uy.y, uy.z, w, h);
    }
};

vec3 unit(double x, double y, double z) {
    return vec3(glm::normalize(dvec3(x, y, z)));
}

// Axes made from two angles: x and y unit and perpendicular to float rounding.
Hung hang(vec3 o, double yaw, double roll, float w, float h, std::string group) {
    dvec3 x(std::cos(yaw), 0, -std::sin(yaw)), z(std::sin(yaw), 0, std::cos(yaw)), down(0, -1, 0);
    dvec3 ux = std::cos(roll) * x + std::sin(roll) * down, uy = glm::cross(ux, z);
    return {o, vec3(ux), vec3(uy), w, h, std::move(group)};
}

std::vector<Hung> pictures() {
    const double q = 3.14159265358979323846 / 2;
    return {
        {vec3(0, 0, 0), vec3(1, 0, 0), vec3(0, -1, 0), 1, 1, "ordinary pictures"},
        {vec3(-1.5f, 2, -4), vec3(1, 0, 0), vec3(0, -1, 0), 3, 2, "ordinary pictures"},
        {vec3(3, 2.5f, 3.5f), vec3(-1, 0, 0), vec3(0, -1, 0), 6, 4, "ordinary pictures"},
        hang(vec3(0.5f, -1, 2), 0.7, 0, 2.5f, 1.25f, "ordinary pictures"),
        hang(vec3(-2, 3, 1), -2.1, 0, 0.75f, 1.5f, "ordinary pictures"),
        hang(vec3(1, 1, 1), 0.4, q, 2, 3, "rotated pictures"),
        hang(vec3(-3, 0.5f, 2), 2.5, 0.6, 1.5f, 1, "rotated pictures"),
        {vec3(0, 0, 5), vec3(0, 0, -1), vec3(1, 0, 0), 4, 3, "rotated pictures"},
        {vec3(2, -1, 0), unit(1, 2, 2), vec3(unit(2, 1, -2)), 1, 2, "rotated pictures"},
        {vec3(20, 0.3f, 3.5f), vec3(-1, 0, 0), vec3(0, -1, 0), 40, 0.25f, "uneven, tiny and huge pictures"},
        hang(vec3(1, 2, -3), 1.1, 0.3, 1e4f, 1e-4f, "uneven, tiny and huge pictures"),
        hang(vec3(0.0005f, 0.4f, 1.4f), 0.2, 0, 1e-3f, 1e-3f, "uneven, tiny and huge pictures"),
        hang(vec3(1e4f, 1e4f, 50), 0, 0, 2e4f, 2e4f, "uneven, tiny and huge pictures"),
        hang(vec3(-2, 1, 0), -0.8, 1.2, 1e-4f, 1e4f, "uneven, tiny and huge pictures"),
    };
}

// Points and directions to move: the picture's corners and centre (in
// picture space for picture2world, in world space for world2picture).
std::vector<vec4> probes(bool toWorld, const Hung& p) {
    std::vector<vec4> t;
    if (toWorld) {
        for (vec4 c : {vec4(0, 0, 0, 1), vec4(1, 0, 0, 1), vec4(0, 1, 0, 1), vec4(1, 1, 0, 1), vec4(0.5f, 0.25f, 0, 1),
                       vec4(0.3f, 0.6f, 2, 1), vec4(-1.5f, 2, -0.5f, 1)})
            t.push_back(c);
    } else {
        dmat4 m = p.picture2world();
        for (dvec4 c : {dvec4(0, 0, 0, 1), dvec4(1, 1, 0, 1), dvec4(0.25, 0.75, 0, 1), dvec4(0.5, 0.5, 1.5, 1),
                        dvec4(2, -1, 0.5, 1)})
            t.push_back(vec4(m * c));
        t.push_back(vec4(0.25f, -0.5f, 1, 1));
    }
    for (vec4 d : {vec4(1, 0, 0, 0), vec4(0, 1, 0, 0), vec4(0, 0, 1, 0), vec4(0.6f, -0.8f, 0.5f, 0)}) t.push_back(d);
    return t;
}

std::vector<FunctionCase> matrixCases(bool toWorld) {
    std::vector<FunctionCase> out;
    for (const Hung& p : pictures())
        for (vec4 t : probes(toWorld, p)) {
            dmat4 m = toWorld ? p.picture2world() : p.world2picture();
            dvec4 want = m * dvec4(t);
            FunctionCase c;
            c.in = {p.o, p.ux, p.uy, p.w, p.h, t};
            c.expected = {want};
            // Each output by its own size: the sum of its four products,
            // each entry rounded from the parts (1/w, R^T, the shift: up to 4
            // roundings) and then multiplied and added (4 more). A tiny x
            // beside a huge y must keep its own digits.
            dmat4 sizes = p.termSizes(toWorld);
            for (int k = 0; k < 4; ++k) {
                double terms = 0;
                for (int col = 0; col < 4; ++col) terms += sizes[col][k] * std::fabs(double(t[col]));
                c.componentTolerance.push_back(roundingBound(8, terms));
            }
            c.tolerance = *std::max_element(c.componentTolerance.begin(), c.componentTolerance.end());
            c.call =
                format("%s(%s) * %s", toWorld ? "picture2world" : "world2picture", p.args().c_str(), show(t).c_str());
            if (toWorld)
                c.group = p.group == "uneven, tiny and huge pictures" ? p.group
                          : t.w == 0                                  ? "directions (w = 0)"
                                                                      : "corners and points";
            else
                c.group = p.group;
            out.push_back(std::move(c));
        }
    return out;
}

std::vector<FunctionCase> model2pictureCases() {
    std::vector<FunctionCase> out;
    std::vector<Hung> hung = pictures();
    std::vector<glm::mat4> toWorld = {
        glm::mat4(1),
        glm::mat4(glm::vec4(0, 0, -1, 0), glm::vec4(0, 1, 0, 0), glm::vec4(1, 0, 0, 0), glm::vec4(0.5f, -1, 2, 1)),
        glm::mat4(glm::vec4(1.5f, 0, 0, 0), glm::vec4(0, 0, 1.5f, 0), glm::vec4(0, -1.5f, 0, 0),
                  glm::vec4(-2, 0, 1, 1)),
    };
    for (int i : {1, 3, 5, 8})
        for (const glm::mat4& m2w : toWorld) {
            glm::mat4 w2p(hung[size_t(i)].world2picture());
            for (vec4 t : {vec4(0, 0, 0, 1), vec4(1, -0.5f, 2, 1), vec4(0.25f, 0.5f, -1, 1), vec4(1, 0, 0, 0),
                           vec4(0, 0.6f, 0.8f, 0)}) {
                dmat4 m = dmat4(w2p) * dmat4(m2w);
                FunctionCase c;
                c.in = {w2p, m2w, t};
                c.expected = {m * dvec4(t)};
                c.tolerance = 2 * kBuiltin * std::max(1.0, maxAbs(dmat4(w2p)[0]) + maxAbs(dmat4(w2p)[3])) * 4;
                c.call = format(
                    "model2picture(world2picture, model2world) * %s, world2picture of picture %d and "
                    "model2world number %d",
                    show(t).c_str(), i + 1, int(&m2w - &toWorld[0]) + 1);
                c.group = t.w == 0 ? "directions (w = 0)" : "points";
                out.push_back(std::move(c));
            }
        }
    return out;
}

std::vector<FunctionCase> normalCases() {
    std::vector<FunctionCase> out;
    for (vec3 n :
         {vec3(0, 0, 1), vec3(0.57f, 0.57f, 0.57f), vec3(-0.3f, 0.9f, 0.1f), vec3(0.93f, 0, 0), vec3(0, -0.5f, 0.3f),
          vec3(2, 1, -2), vec3(1e-3f, -2e-3f, 2e-3f), vec3(300, -400, 0), vec3(0.1f, 0.2f, -0.95f), vec3(0),
          // No component positive: -x alone, and the negative octant.
          vec3(-0.93f, 0, 0), vec3(-0.2f, -0.3f, -0.9f),
          // Squared lengths a float cannot hold: 2.5e-59 and 2.6e61.
          vec3(3e-30f, -4e-30f, 0), vec3(0, 1e-30f, 2e-30f), vec3(3e30f, 4e30f, -1e30f), vec3(-1e30f, 0, 1e30f),
          vec3(-2e-30f, -1e-30f, -2e-30f)}) {
        FunctionCase c;
        c.in = {n};
        dvec3 d(n);
        c.expected = {glm::length(d) > 0 ? d / glm::length(d) : dvec3(0)};
        c.tolerance = kBuiltin;
        c.call = "surfaceNormal(" + show(n) + ")";
        double size = glm::length(d);
        c.group = n == vec3(0)                  ? "the zero vector"
                  : size < 1e-19 || size > 1e19 ? "tiny and huge normals"
                                                : "short and long normals";
        out.push_back(std::move(c));
    }
    return out;
}

std::vector<FunctionCase> towardsCases() {
    std::vector<FunctionCase> out;
    struct PQ {
        vec3 p, q;
        const char* group;
    };
    for (PQ c0 : {PQ{vec3(0, 0, 1), vec3(0, 0.4f, 3.2f), "ordinary points"},
                  PQ{vec3(0.6f, 0.8f, 0), vec3(4, 5, 6), "ordinary points"},
                  PQ{vec3(-0.5f, 0.1f, 0.86f), vec3(0, 0, 3), "ordinary points"},
                  PQ{vec3(1, 2, 3), vec3(-1, 0, 1), "ordinary points"},
                  PQ{vec3(0, -1, 0), vec3(0, 0.4f, 3.2f), "ordinary points"},
                  PQ{vec3(0.2f, 0.3f, 0.93f), vec3(0, 0, 80), "very far and very close"},
                  PQ{vec3(0.6f, 0, 0.8f), vec3(1e5f, 2e5f, -1e5f), "very far and very close"},
                  PQ{vec3(0, 0, 1), vec3(1e-5f, 0, 1.00002f), "very far and very close"},
                  // q - p of 5e-30 and 5.1e30: its squared length is 0 or infinite in float.
                  PQ{vec3(1e-30f, 0, 0), vec3(4e-30f, 4e-30f, 0), "tiny and huge distances"},
                  PQ{vec3(0, 2e-30f, 1e-30f), vec3(0, -2e-30f, 4e-30f), "tiny and huge distances"},
                  PQ{vec3(-1e30f, 2e30f, 0), vec3(2e30f, -2e30f, 1e30f), "tiny and huge distances"},
                  PQ{vec3(0.5f, 0.5f, 0.7f), vec3(0.5f, 0.5f, 0.7f), "p = q"}, PQ{vec3(0), vec3(0), "p = q"}}) {
        FunctionCase c;
        c.in = {c0.p, c0.q};
        dvec3 d = dvec3(c0.q) - dvec3(c0.p);
        c.expected = {glm::length(d) > 0 ? d / glm::length(d) : dvec3(0)};
        // q - p rounds once in float, per component, by at most u of the
        // larger, except where it is exact (Sterbenz: q and p within a
        // factor 2 of each other, or one of them 0); then the direction
        // moves by that over |q - p| (the condition number), on top of
        // normalize's own kBuiltin.
        double rounding = 0;
        for (int k = 0; k < 3; ++k) {
            double a = c0.p[k], b = c0.q[k];
            bool exact =
                a == 0 || b == 0 || (a * b > 0 && std::fabs(b) / 2 <= std::fabs(a) && std::fabs(a) <= 2 * std::fabs(b));
            if (!exact) rounding += std::pow(roundingBound(1, std::max(std::fabs(a), std::fabs(b))), 2);
        }
        c.tolerance = kBuiltin + std::sqrt(rounding) / std::max(glm::length(d), 1e-30);
        if (glm::length(d) == 0) c.tolerance = 0;
        c.call = "unitTowards(" + show(c0.p) + ", " + show(c0.q) + ")";
        c.group = c0.group;
        out.push_back(std::move(c));
    }
    return out;
}

std::vector<FunctionCase> specularCases() {
    std::vector<FunctionCase> out;
    auto add = [&](dvec3 n, dvec3 l, dvec3 v, float alpha) {
        vec3 nf = vec3(glm::normalize(n)), lf = vec3(glm::normalize(l)), vf = vec3(glm::normalize(v));
        dvec3 N(nf), L(lf), V(vf);
        double nl = glm::dot(N, L);
        dvec3 rl = 2 * nl * N - L;
        double rv = glm::dot(rl, V);
        double want = nl <= 0 ? 0 : std::pow(std::max(rv, 0.0), double(alpha));
        FunctionCase c;
        c.in = {nf, lf, vf, alpha};
        c.expected = {want};
        // r_l and its dot with v: 8 roundings of terms up to 2, which pow
        // amplifies by alpha / (r_l . v) relative; pow itself, as exp2 of
        // alpha log2(x), adds (3 + 2 |log2 of the result|) u relative (the
        // bound GLSL 4 sets for exp2 and log2; 3.30 sets none).
        double pows = want > 0 ? roundingBound(3 + 2 * std::fabs(std::log2(want)), want) : 0;
        double amplified = want > 0 ? double(alpha) * want * roundingBound(8, 2) / rv : 0;
        c.tolerance = kBuiltin + pows + amplified;
        c.call = "specular(" + show(nf) + ", " + show(lf) + ", " + show(vf) + format(", %g)", alpha);
        c.group = nl <= 0 ? "light behind the surface" : rv < 0 ? "dot(r_l, v) < 0" : "lit side";
        out.push_back(std::move(c));
    };
    for (float alpha : {1.0f, 20.0f, 200.0f, 1000.0f}) {
        add({0, 0, 1}, {0, 0, 1}, {0, 0, 1}, alpha);             // head-on: 1
        add({0, 0, 1}, {0.2, 0.1, 1}, {-0.2, -0.1, 1}, alpha);   // the mirror direction: 1
        add({0, 0, 1}, {0.3, 0.2, 1}, {-0.25, -0.2, 1}, alpha);  // just beside it
        add({0.3, 0.4, 0.87}, {1, 1, 1}, {0, 0.1, 1}, alpha);
        add({0, 1, 0}, {0.5, 1, 0.2}, {0.9, 0.1, 0.1}, alpha);  // dot(r_l, v) < 0
        add({0, 0, 1}, {0, 0.6, 0.8}, {0, 0.6, 0.8}, alpha);    // dot(r_l, v) < 0
        add({0, 0, 1}, {0.3, 0, -1}, {-0.3, 0, 1}, alpha);      // light behind
        add({1, 0, 0}, {-1, 0.1, 0}, {1, 0, 0}, alpha);         // light behind
    }
    add({0, 0, 1}, {1, 0, 0}, {-1, 0, 0.001}, 200);  // grazing light: n . l = 0
    // Light behind, and still dot(r_l, v) > 0 (0.98): only the guard gives 0.
    add({0, 0, 1}, {-0.995, 0, -0.0995}, {0.995, 0, 0.0995}, 20);
    add({0, 0, 1}, {-0.995, 0, -0.0995}, {0.995, 0, 0.0995}, 200);
    return out;
}

std::vector<FunctionCase> reflectCases() {
    std::vector<FunctionCase> out;
    auto add = [&](dvec3 n, dvec3 v, const char* group) {
        vec3 nf = vec3(glm::normalize(n)), vf = vec3(glm::normalize(v));
        dvec3 N(nf), V(vf);
        FunctionCase c;
        c.in = {nf, vf};
        c.expected = {2 * glm::dot(N, V) * N - V};
        c.tolerance = kBuiltin;
        c.call = "reflectEye(" + show(nf) + ", " + show(vf) + ")";
        c.group = group;
        out.push_back(std::move(c));
    };
    for (dvec3 n : {dvec3(0, 0, 1), dvec3(0.3, 0.4, 0.87), dvec3(-1, 0.2, 0.1), dvec3(0, -1, 0)})
        for (dvec3 v : {dvec3(0, 0.2, 1), dvec3(0.5, 0.5, 0.7), dvec3(-0.3, 0.1, 0.9), dvec3(0.1, -0.9, 0.3)})
            if (glm::dot(n, v) > 0.05) add(n, v, "ordinary directions");
    add({0, 0, 1}, {0, 0, 1}, "grazing and head-on");  // head-on: r = v
    add({0, 1, 0}, {0, 1, 0}, "grazing and head-on");
    add({0, 0, 1}, {1, 0, 1e-4}, "grazing and head-on");   // grazing: r close to -v mirrored
    add({0, 0, 1}, {0.6, 0.8, 0}, "grazing and head-on");  // exactly grazing: r = -v
    add({0.6, 0, 0.8}, {0, 1, 0}, "grazing and head-on");
    return out;
}

// p' + s r' meets z = 0 in picture space, computed from the float inputs.
std::vector<FunctionCase> intersectCases() {
    std::vector<FunctionCase> out;
    auto add = [&](vec3 p, vec3 r, const glm::mat4& m, const std::string& name, const char* group) {
        dvec4 pp = dmat4(m) * dvec4(dvec3(p), 1), rp = dmat4(m) * dvec4(dvec3(r), 0);
        dvec3 want(-1, 0, 0);
        if (rp.z != 0) {
            double s = -pp.z / rp.z;
            double x = pp.x + s * rp.x, y = pp.y + s * rp.y;
            if (s >= 0 && x >= 0 && x <= 1 && y >= 0 && y <= 1) want = dvec3(s, x, y);
        }
        // A case in the wrong group would charge a mistake twice, with the wrong hint.
        const std::string g = group;
        const bool hit = want.x >= 0, behind = rp.z != 0 && -pp.z / rp.z < 0;
        if ((g == "hits inside" && !hit) || (g == "misses outside [0, 1]" && (hit || behind)) ||
            (g == "behind (s < 0)" && !behind))
            throw Error("reference/03-mirror.cpp: intersectPicture case " + show(p) + ", " + show(r) + " is not " + g);
        FunctionCase c;
        c.in = {p, r, m};
        c.expected = {want};
        c.tolerance = want.x < 0 ? 0 : 1e-5 * std::max(1.0, want.x);
        c.call = "intersectPicture(" + show(p) + ", " + show(r) + ", " + name + ", xy)";
        c.group = group;
        out.push_back(std::move(c));
    };
    const glm::mat4 id(1);
    // A picture 3 x 2 at (-1.5, 1, -4) facing +z, and the same turned round.
    Hung wall{vec3(-1.5f, 1, -4), vec3(1, 0, 0), vec3(0, -1, 0), 3, 2, ""};
    glm::mat4 toWall(wall.world2picture());
    Hung turned = hang(vec3(2, 2, 2), 2.4, 0.5, 4, 3, "");
    glm::mat4 toTurned(turned.world2picture());
    const std::string idName = "mat4(1.0)", wallName = "world2picture(" + wall.args() + ")",
                      turnedName = "world2picture(" + turned.args() + ")";
    // Hits inside.
    add({0.25f, 0.5f, 1}, {0, 0, -1}, id, idName, "hits inside");
    add({0.5f, 0.5f, -2}, {0.1f, 0.2f, 1}, id, idName, "hits inside");
    add({0, 0, 1}, {0.1f, -0.1f, -1}, toWall, wallName, "hits inside");
    add({0.3f, -0.2f, 0.9f}, {-0.2f, 0.3f, -2}, toWall, wallName, "hits inside");
    add({0, 0, 0}, {0.8f, 0.3f, 0.9f}, toTurned, turnedName, "hits inside");
    add({0.5f, 0.5f, 0.5f}, {-0.6f, -0.5f, -0.4f}, toTurned, turnedName, "hits inside");
    add({0.6f, 0.4f, 3}, {0, 0, -0.004f}, id, idName, "hits inside");  // r not unit: s = 750
    // Misses outside the picture.
    add({0, 0, 1}, {0.9f, 0.1f, -1}, toWall, wallName, "misses outside [0, 1]");
    add({0, 0, 1}, {0, 0.5f, -1}, toWall, wallName, "misses outside [0, 1]");
    add({1.5f, 0.5f, 1}, {0, 0, -1}, id, idName, "misses outside [0, 1]");
    add({0.5f, -0.25f, 1}, {0, 0, -1}, id, idName, "misses outside [0, 1]");
    add({0, 0, 0}, {0.8f, 2, 0.9f}, toTurned, turnedName, "misses outside [0, 1]");
    add({-0.25f, 0.5f, 1}, {0, 0, -1}, id, idName, "misses outside [0, 1]");  // x < 0
    add({0.5f, 1.25f, 1}, {0, 0, -1}, id, idName, "misses outside [0, 1]");   // y > 1
    // Behind: the line meets the picture, the ray does not.
    add({0.5f, 0.5f, 1}, {0, 0, 1}, id, idName, "behind (s < 0)");
    add({0, 0, 1}, {-0.1f, 0.2f, 1}, toWall, wallName, "behind (s < 0)");
    add({0.2f, 0.8f, -0.5f}, {0.1f, 0, -1}, id, idName, "behind (s < 0)");
    add({0, 0, 0}, {-0.8f, -0.3f, -0.9f}, toTurned, turnedName, "behind (s < 0)");
    // Parallel and nearly parallel to the plane.
    add({0.5f, 0.5f, 1}, {1, 0, 0}, id, idName, "parallel and nearly parallel");
    add({0.5f, 0.5f, 0}, {0, 1, 0}, id, idName, "parallel and nearly parallel");  // in the plane
    add({0.5f, 0.5f, 1}, {1, 0.5f, -1e-30f}, id, idName, "parallel and nearly parallel");
    add({0.5f, 0.5f, 1}, {0, 1, -1e-7f}, id, idName, "parallel and nearly parallel");
    add({0.5f, 0.5f, 1}, {1e-20f, 0, -1e-30f}, id, idName, "parallel and nearly parallel");
    add({0, 0, 1}, {1, 0, 0}, toWall, wallName, "parallel and nearly parallel");
    // Nearly parallel and still a hit: |r'_z| far below any epsilon a guard might pick.
    add({0.1f, 0.5f, 5e-4f}, {1e-4f, 0, -1e-6f}, id, idName, "parallel and nearly parallel");  // s = 500
    add({0.2f, 0.5f, 1e-6f}, {1, 0, -2e-6f}, id, idName, "parallel and nearly parallel");      // s = 0.5
    // A ray broken further up (an infinite or NaN component): a miss, never NaN.
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    add({0.5f, 0.5f, inf}, {0, 0, -1}, id, idName, "broken rays");
    add({0.5f, 0.5f, 1}, {inf, 0, -1}, id, idName, "broken rays");
    add({nan, 0.5f, 1}, {0, 0, -1}, id, idName, "broken rays");
    add({0.5f, 0.5f, 1}, {0, nan, -1}, id, idName, "broken rays");
    add({0.5f, 0.5f, 1}, {0, 0, nan}, id, idName, "broken rays");
    // On the border and the corners: values exact in float, so a hit on the edge is a hit.
    add({1, 0.5f, 1}, {0, 0, -1}, id, idName, "on the border and corners");
    add({0, 0.5f, 2}, {0, 0, -0.5f}, id, idName, "on the border and corners");
    add({0.5f, 1, 1}, {0, 0, -1}, id, idName, "on the border and corners");
    add({0.25f, 0, 1}, {0, 0, -2}, id, idName, "on the border and corners");
    add({0, 0, 1}, {0, 0, -1}, id, idName, "on the border and corners");
    add({1, 1, 1}, {0, 0, -1}, id, idName, "on the border and corners");
    add({0.5f, 0.5f, 0}, {0, 0, -1}, id, idName, "on the border and corners");  // s = 0: on the picture
    add({1.5f, 0.5f, 1}, {-0.5f, 0, -1}, id, idName, "on the border and corners");
    return out;
}

std::vector<FunctionCase> colorCases() {
    std::vector<FunctionCase> out;
    sampling::CodeTexture t{7, 5, glm::dvec4(0)};
    const int clamp = codes::kClampToEdge;
    for (glm::vec2 xy : {glm::vec2(0.5f, 0.5f), glm::vec2(0.2f, 0.7f), glm::vec2(0.9f, 0.15f), glm::vec2(0.37f, 0.43f),
                         glm::vec2(0.66f, 0.9f), glm::vec2(0, 0), glm::vec2(1, 1), glm::vec2(1, 0), glm::vec2(0, 1),
                         glm::vec2(0.5f, 0), glm::vec2(1, 0.3f)}) {
        FunctionCase c;
        c.in = {0, xy};
        c.expected = {sampling::bilinear(t, xy, 0, {clamp, clamp})};
        c.tolerance = 2e-3;  // bilinear weights have 8 bits of fraction on many GPUs
        c.call = format("pictureColor(picture, vec2(%g, %g))", xy.x, xy.y);
        c.group = xy.x > 0 && xy.x < 1 && xy.y > 0 && xy.y < 1 ? "inside" : "edges and corners";
        out.push_back(c);
        // The same point of the picture with its mip levels: still level 0.
        c.in = {1, xy};
        c.call = format("pictureColor(mipmappedPicture, vec2(%g, %g))", xy.x, xy.y);
        c.group = "a mipmapped picture";
        out.push_back(std::move(c));
    }
    return out;
}

std::vector<FunctionCase> nearerCases() {
    std::vector<FunctionCase> out;
    for (glm::vec2 sb : {glm::vec2(1, 2), glm::vec2(2, 1), glm::vec2(0.5f, 0.5f), glm::vec2(0, 3), glm::vec2(3000, 2),
                         glm::vec2(1e-6f, 1), glm::vec2(2, -1), glm::vec2(0, -1), glm::vec2(5, -1), glm::vec2(-1, 2),
                         glm::vec2(-1, -1), glm::vec2(-1, 0), glm::vec2(1, 0), glm::vec2(0, 0)}) {
        FunctionCase c;
        c.in = {sb.x, sb.y};
        c.expected = {sb.x >= 0 && (sb.y < 0 || sb.x < sb.y)};
        c.call = format("nearer(%g, %g)", sb.x, sb.y);
        c.group = sb.x < 0 ? "s a miss" : sb.y < 0 ? "no best yet" : "both hits";
        out.push_back(std::move(c));
    }
    return out;
}

const bool registered = [] {
    registerCaseGenerator("03-mirror", "L3.1", [] { return matrixCases(true); });
    registerCaseGenerator("03-mirror", "L3.2", [] { return matrixCases(false); });
    registerCaseGenerator("03-mirror", "L3.3", model2pictureCases);
    registerCaseGenerator("03-mirror", "L3.4", normalCases);
    registerCaseGenerator("03-mirror", "L3.5", towardsCases);
    registerCaseGenerator("03-mirror", "L3.6", specularCases);
    registerCaseGenerator("03-mirror", "L3.7", reflectCases);
    registerCaseGenerator("03-mirror", "L3.8", intersectCases);
    registerCaseGenerator("03-mirror", "L3.9", colorCases);
    registerCaseGenerator("03-mirror", "L3.10", nearerCases);
    return true;
}();

}  // namespace
}  // namespace texmap
