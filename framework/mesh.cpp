#include "framework/mesh.h"

#include <algorithm>
#include <cmath>

#include "framework/error.h"

namespace texmap {

static constexpr float kPi = 3.14159265358979f;

MeshData makeSquare() {
    MeshData m;
    m.positions = {{-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}, {1, 1, 0}};
    m.normals.assign(4, {0, 0, 1});
    // Image row 0 is the top, so the top edge (y = 1) gets t = 0.
    m.texCoords = {{0, 1}, {1, 1}, {0, 0}, {1, 0}};
    m.indices = {0, 1, 2, 2, 1, 3};
    return m;
}

MeshData makeSphere(int slices, int stacks) {
    MeshData m;
    for (int i = 0; i <= stacks; ++i) {
        float v = float(i) / float(stacks), theta = v * kPi;  // 0 at the north pole (y = 1)
        for (int j = 0; j <= slices; ++j) {
            // At a pole all slices meet at one point; give each its own vertex
            // with u at the middle of its slice, so the pole triangles are not
            // all squeezed to one edge of the texture.
            bool pole = i == 0 || i == stacks;
            float u = (float(j) + (pole ? 0.5f : 0.0f)) / float(slices), phi = u * 2 * kPi;
            glm::vec3 p(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
            if (pole) p = glm::vec3(0, i == 0 ? 1 : -1, 0);
            m.positions.push_back(p);
            m.normals.push_back(p);
            m.texCoords.push_back({u, v});
        }
    }
    const unsigned row = unsigned(slices) + 1;
    for (int i = 0; i < stacks; ++i)
        for (int j = 0; j < slices; ++j) {
            unsigned a = unsigned(i) * row + unsigned(j), b = a + 1, c = a + row, d = c + 1;
            if (i != 0) m.indices.insert(m.indices.end(), {a, c, b});
            if (i != stacks - 1) m.indices.insert(m.indices.end(), {b, c, d});
        }
    return m;
}

// Appends a flat polygon (convex, counter-clockwise seen from outside).
static void addFacet(MeshData& m, const std::vector<glm::vec3>& corners, const std::vector<glm::vec2>& uvs) {
    glm::vec3 n = glm::normalize(glm::cross(corners[1] - corners[0], corners[2] - corners[0]));
    // Every shape here is convex around the origin: outward means away from it.
    if (glm::dot(n, corners[0]) < 0) n = -n;
    unsigned base = unsigned(m.positions.size());
    for (size_t i = 0; i < corners.size(); ++i) {
        m.positions.push_back(corners[i]);
        m.normals.push_back(n);
        m.texCoords.push_back(uvs.empty() ? glm::vec2(0) : uvs[i]);
    }
    for (unsigned i = 1; i + 1 < corners.size(); ++i) m.indices.insert(m.indices.end(), {base, base + i, base + i + 1});
}

MeshData makeCube() {
    MeshData m;
    const glm::vec2 uv[4] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};  // same orientation as the square
    const glm::vec3 axes[6][3] = {                             // normal, right, up
                                  {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
                                  {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                                  {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}};
    for (const auto& f : axes) {
        glm::vec3 n = f[0] * 0.5f, r = f[1] * 0.5f, u = f[2] * 0.5f;
        addFacet(m, {n - r - u, n + r - u, n + r + u, n - r + u}, {uv[0], uv[1], uv[2], uv[3]});
    }
    return m;
}

MeshData makeDiamond(int sides) {
    // Proportions of a round brilliant with girdle radius 1: table 56% of the
    // diameter, crown angle 34.5 degrees, pavilion angle 40.75 degrees.
    const float table = 0.56f, girdle = 0.03f;
    const float crown = (1 - table) * std::tan(34.5f * kPi / 180);
    const float pavilion = std::tan(40.75f * kPi / 180);
    auto ring = [&](float radius, float y, int k) {
        float a = 2 * kPi * float(k) / float(sides);
        return glm::vec3(radius * std::cos(a), y, -radius * std::sin(a));
    };
    MeshData m;
    std::vector<glm::vec3> top;
    for (int k = 0; k < sides; ++k) top.push_back(ring(table, girdle + crown, k));
    addFacet(m, top, {});
    for (int k = 0; k < sides; ++k) {
        glm::vec3 t0 = ring(table, girdle + crown, k), t1 = ring(table, girdle + crown, k + 1);
        glm::vec3 g0 = ring(1, girdle, k), g1 = ring(1, girdle, k + 1);
        glm::vec3 b0 = ring(1, 0, k), b1 = ring(1, 0, k + 1);
        addFacet(m, {g0, g1, t1, t0}, {});                      // crown
        addFacet(m, {b0, b1, g1, g0}, {});                      // girdle band
        addFacet(m, {b1, b0, glm::vec3(0, -pavilion, 0)}, {});  // pavilion to the culet
    }
    return m;
}

const std::vector<std::string>& meshNames() {
    static const std::vector<std::string> names = {"square", "sphere", "coarse-sphere", "cube", "diamond"};
    return names;
}

std::string meshNameList() {
    const auto& n = meshNames();
    std::string list;
    for (size_t i = 0; i < n.size(); ++i) list += (i == 0 ? "" : i + 1 == n.size() ? " or " : ", ") + n[i];
    return list;
}

bool isMeshName(const std::string& n) {
    return std::find(meshNames().begin(), meshNames().end(), n) != meshNames().end();
}

MeshData makeMesh(const std::string& name) {
    if (name == "square") return makeSquare();
    if (name == "sphere") return makeSphere();
    // 12 x 6: between vertices its interpolated normals are as short as 0.93,
    // so a shader that does not renormalize them shows it.
    if (name == "coarse-sphere") return makeSphere(12, 6);
    if (name == "cube") return makeCube();
    if (name == "diamond") return makeDiamond();
    throw Error("unknown mesh '" + name + "' (expected " + meshNameList() + ")");
}

Mesh::Mesh(const MeshData& d)
    : positions_(GL_ARRAY_BUFFER, d.positions),
      normals_(GL_ARRAY_BUFFER, d.normals),
      texCoords_(GL_ARRAY_BUFFER, d.texCoords),
      count_(GLsizei(d.indices.size())) {
    vao_.bind();
    vao_.attribute(0, "position", positions_, 3);
    vao_.attribute(1, "normal", normals_, 3);
    vao_.attribute(2, "texCoords", texCoords_, 2);
    indices_ = Buffer(GL_ELEMENT_ARRAY_BUFFER, d.indices);
    vao_.indices(indices_);
    glBindVertexArray(0);
}

void Mesh::draw() const {
    vao_.bind();
    glDrawElements(GL_TRIANGLES, count_, GL_UNSIGNED_INT, nullptr);
}

}  // namespace texmap
