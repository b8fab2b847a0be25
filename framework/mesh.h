// mesh.h: the lecture's shapes as plain arrays (MeshData), and the same on
// the GPU (Mesh). Attributes: 0 position, 1 normal, 2 texCoords, matching
// the names every lab shader uses.
#pragma once
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "framework/buffer.h"

namespace texmap {

struct MeshData {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec2> texCoords;
    std::vector<unsigned> indices;  // triangles
};

// The square (-1,-1,0)..(1,1,0) as two triangles, with the lecture's table:
// (-1,-1)->(0,1), (1,-1)->(1,1), (-1,1)->(0,0), (1,1)->(1,0).
MeshData makeSquare();
// Unit sphere: `slices` around the axis (y), `stacks` pole to pole. The seam
// column is duplicated (u = 0 and u = 1) and each pole has one vertex per
// slice, so texture coordinates never interpolate across the seam.
MeshData makeSphere(int slices = 64, int stacks = 32);
// Unit cube centred at the origin, one face per texture.
MeshData makeCube();
// A round brilliant: table on top (y up), crown, girdle, pavilion to a
// culet point. Every facet has its own vertices, so normals are flat.
MeshData makeDiamond(int sides = 16);
// By name, for scene files: "square", "sphere", "coarse-sphere" (12 x 6), "cube", "diamond".
MeshData makeMesh(const std::string& name);
bool isMeshName(const std::string& name);
const std::vector<std::string>& meshNames();  // every name makeMesh knows, in that order
std::string meshNameList();                   // "square, sphere, ... or diamond", for messages

class Mesh {
  public:
    explicit Mesh(const MeshData& data);
    // Binds the VAO and draws every triangle.
    void draw() const;
    GLsizei indexCount() const { return count_; }

  private:
    VertexArray vao_;
    Buffer positions_, normals_, texCoords_, indices_;
    GLsizei count_ = 0;
};

}  // namespace texmap
