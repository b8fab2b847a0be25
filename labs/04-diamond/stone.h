// labs/04-diamond/stone.h: the stone as lab 4's lab.frag traces it. The
// spheres are traced as the exact unit sphere; any other mesh by its
// facets' planes, which lab.cpp hands to lab.frag and the inspector follows.
// Header-only, as lab 3's pictures.h: the build compiles each lab's lab.cpp.
#pragma once
#include <glm/glm.hpp>
#include <map>
#include <string>
#include <vector>

#include "framework/mesh.h"

namespace texmap {

inline bool isFaceted(const std::string& mesh) {
    return mesh != "sphere" && mesh != "coarse-sphere";
}

// A faceted stone's planes dot(n, x) = h as (n, h), n outward: one per
// facet of the mesh, read off its flat normals. A ray inside leaves through
// the nearest plane it heads out of (our faceted meshes are convex; the
// square is one plane, which a ray through it never heads out of).
inline const std::vector<glm::vec4>& facetsOf(const std::string& mesh) {
    static std::map<std::string, std::vector<glm::vec4>> cache;
    auto [it, added] = cache.try_emplace(mesh);
    if (!added) return it->second;
    MeshData m = makeMesh(mesh);
    for (size_t i = 0; i < m.indices.size(); i += 3) {
        glm::vec3 n = m.normals[m.indices[i]];
        glm::vec4 plane(n, glm::dot(n, m.positions[m.indices[i]]));
        bool known = false;
        for (const glm::vec4& f : it->second) known |= glm::length(f - plane) < 1e-5f;
        if (!known) it->second.push_back(plane);
    }
    return it->second;
}

}  // namespace texmap
