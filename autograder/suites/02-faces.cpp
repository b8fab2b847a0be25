// Lab 2's function tests as the student sees them: signatures, the texture
// lookupFace reads, and how the texture matrix is applied. Cases and
// expected values: autograder/reference/, or the recorded visible cases.
#include "autograder/functions.h"
#include "autograder/suites/code_textures.h"

namespace texmap {
namespace {

// The lab applies the matrix to (s, t, 1) and keeps xy: so does the test, so
// any matrix that moves every point where the lab needs it is right.
const char* kUprightApplied = R"(vec2 uprightApplied(vec2 st) { return (uprightTextureMatrix() * vec3(st, 1.0)).xy; }
)";

FunctionSuite suite(const char* task, const std::string& signature) {
    FunctionSuite s;
    s.lab = "02-faces", s.task = task, s.signature = signature;
    return s;
}

const bool registered = [] {
    FunctionSuite lookup = suite("L2.1", "vec4 lookupFace(sampler2D t, vec2 texCoords)");
    lookup.samplers = {"code8x8", "code8x8clamped"}, lookup.bind = codes::bindLookupTexture;
    registerFunctionSuite(lookup);
    FunctionSuite upright = suite("L2.2", "vec2 uprightApplied(vec2 st)");
    upright.function = "uprightTextureMatrix", upright.adapter = kUprightApplied;
    registerFunctionSuite(upright);
    registerFunctionSuite(suite("L2.3", "vec2 sphereTexCoordsXY(vec3 pModel)"));
    FunctionSuite latLong = suite("L2.4", "vec2 sphereTexCoordsLatLong(vec3 pModel)");
    latLong.periods = {1, 0};  // u goes round the sphere; v does not
    registerFunctionSuite(latLong);
    return true;
}();

}  // namespace
}  // namespace texmap
