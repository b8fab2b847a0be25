#include "framework/mesh.h"

#include <gtest/gtest.h>

#include <cmath>

#include "framework/error.h"

namespace texmap {
namespace {

void expectUnitOutwardNormals(const MeshData& m) {
    ASSERT_EQ(m.positions.size(), m.normals.size());
    ASSERT_EQ(m.positions.size(), m.texCoords.size());
    for (size_t i = 0; i < m.normals.size(); ++i) {
        EXPECT_NEAR(glm::length(m.normals[i]), 1.0f, 1e-5f) << "vertex " << i;
        EXPECT_GE(glm::dot(m.normals[i], m.positions[i]), -1e-6f) << "vertex " << i << " points inwards";
    }
    ASSERT_EQ(m.indices.size() % 3, 0u);
    for (unsigned index : m.indices) ASSERT_LT(index, m.positions.size());
}

TEST(Mesh, SquareHasTheLectureTable) {
    MeshData m = makeSquare();
    ASSERT_EQ(m.positions.size(), 4u);
    auto uvAt = [&](float x, float y) {
        for (size_t i = 0; i < 4; ++i)
            if (m.positions[i] == glm::vec3(x, y, 0)) return m.texCoords[i];
        ADD_FAILURE() << "no corner " << x << "," << y;
        return glm::vec2(-1);
    };
    EXPECT_EQ(uvAt(-1, -1), glm::vec2(0, 1));
    EXPECT_EQ(uvAt(1, -1), glm::vec2(1, 1));
    EXPECT_EQ(uvAt(-1, 1), glm::vec2(0, 0));
    EXPECT_EQ(uvAt(1, 1), glm::vec2(1, 0));
    EXPECT_EQ(m.indices.size(), 6u);
}

TEST(Mesh, SphereIsUnitWithOutwardNormalsAndADuplicatedSeam) {
    MeshData m = makeSphere(16, 8);
    expectUnitOutwardNormals(m);
    int seamStart = 0, seamEnd = 0;
    for (size_t i = 0; i < m.positions.size(); ++i) {
        EXPECT_NEAR(glm::length(m.positions[i]), 1.0f, 1e-5f);
        EXPECT_TRUE(std::isfinite(m.texCoords[i].x) && std::isfinite(m.texCoords[i].y));
        if (m.texCoords[i].x == 0.0f) seamStart++;
        if (m.texCoords[i].x == 1.0f) seamEnd++;
    }
    // Rows 1..7 each have one vertex at u = 0 and one at u = 1; the poles
    // have their u at slice middles.
    EXPECT_EQ(seamStart, 7);
    EXPECT_EQ(seamEnd, 7);
    // No degenerate triangles at the poles.
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
        EXPECT_GT(glm::length(glm::cross(b - a, c - a)), 1e-6f) << "triangle " << t / 3;
    }
}

TEST(Mesh, DiamondFacetsAreFlat) {
    MeshData m = makeDiamond(16);
    expectUnitOutwardNormals(m);
    // Every triangle's three normals are the same facet normal, and that
    // normal is perpendicular to the triangle.
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        unsigned a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
        EXPECT_EQ(m.normals[a], m.normals[b]);
        EXPECT_EQ(m.normals[a], m.normals[c]);
        EXPECT_NEAR(glm::dot(m.normals[a], m.positions[b] - m.positions[a]), 0.0f, 1e-5f);
    }
}

// Lab 3 needs a mesh where renormalizing per fragment shows: at a triangle's
// centre the interpolated normal of the 12 x 6 sphere is visibly short.
TEST(Mesh, TheCoarseSphereInterpolatesNormalsWellShortOfUnitLength) {
    MeshData m = makeMesh("coarse-sphere");
    expectUnitOutwardNormals(m);
    float shortest = 1;
    for (size_t i = 0; i + 2 < m.indices.size(); i += 3) {
        glm::vec3 n = m.normals[m.indices[i]] + m.normals[m.indices[i + 1]] + m.normals[m.indices[i + 2]];
        shortest = std::min(shortest, glm::length(n / 3.0f));
    }
    EXPECT_LT(shortest, 0.95f);
    EXPECT_GT(shortest, 0.5f);
}

TEST(Mesh, CubeHasSixFacesAndUnknownNamesAreRejected) {
    MeshData m = makeCube();
    expectUnitOutwardNormals(m);
    EXPECT_EQ(m.indices.size(), 36u);
    EXPECT_THROW(makeMesh("teapot"), Error);
    for (const char* name : {"square", "sphere", "coarse-sphere", "cube", "diamond"}) EXPECT_TRUE(isMeshName(name));
}

}  // namespace
}  // namespace texmap
