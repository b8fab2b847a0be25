// The inspector's rows that would state a task's answer (inspect_parts.h):
// why a ray misses a picture says how intersectPicture decides, and the
// lecture's two seam candidates say how sampleSeamless does. They exist
// only in the instructor's repository, beside the solutions.
#include <cmath>

#include "autograder/inspect_parts.h"
#include "framework/format.h"

namespace texmap::inspector {
namespace {

// p' + t r' reaches z = 0 at t = -p'_z / r'_z: behind p, parallel, or outside [0,1]^2.
void whyMisses(Functions&, const InspectRequest&, Traced& t) {
    for (Row& row : t.rows) {
        const std::string suffix = ": s";
        if (row.name.size() < suffix.size() ||
            row.name.compare(row.name.size() - suffix.size(), suffix.size(), suffix) != 0)
            continue;
        if (row.note != "miss" || row.values.empty()) continue;
        const std::string at = row.name.substr(0, row.name.size() - 1);  // "picture 2: "
        const Row* pP = findRow(t.rows, at + "p'");
        const Row* dP = findRow(t.rows, at + "r'")   ? findRow(t.rows, at + "r'")
                        : findRow(t.rows, at + "d'") ? findRow(t.rows, at + "d'")
                                                     : findRow(t.rows, at + "v''");
        if (!pP || !dP || pP->values.size() < 3 || dP->values.size() < 3) continue;
        const double pz = pP->values[2], dz = dP->values[2];
        const double s = dz == 0 ? 0 : -pz / dz;
        const double x = pP->values[0] + s * dP->values[0], y = pP->values[1] + s * dP->values[1];
        row.note = std::fabs(dz) < 1e-7 ? "miss: the ray is parallel to the picture's plane"
                   : s < 0              ? "miss: the picture's plane is behind p"
                                        : format("miss: the plane is met outside the picture, at (%.3g, %.3g)", x, y);
    }
}

// The lecture's seam fix: u and its twin u - 1/2 wrapped to [-1/2, 1/2),
// each with its own step to the next pixel; the smaller step is the one to
// filter by. At step 5, which of the two the folder's sampleSeamless used.
void seamCandidates(Functions& f, const InspectRequest& q, Traced& t) {
    if (q.step <= 2) return;
    const std::string main =
        "in vec3 pModel; out vec4 outColor;\n"
        "void main() { float u = sphereTexCoordsLatLong(pModel).x;\n"
        "    float twin = fract(u + 0.5) - 0.5;\n"
        "    outColor = vec4(u, twin, fwidth(u), fwidth(twin)); }\n";
    glm::vec4 c;
    renderVarying(f, q, main).get(q.x, q.y, &c.x, 4);
    t.rows.push_back({"seam candidate u, and its step (fwidth)", {c.x, c.z}, ""});
    t.rows.push_back({"seam candidate fract(u + 1/2) - 1/2, and its step", {c.y, c.w}, ""});
    // The twin only where it is clearly the smaller: away from the seam both steps are the same.
    const bool twin = c.w < 0.5f * c.z;
    t.rows.push_back({"the candidate to filter by (the smaller step)",
                      {twin ? 2.0 : 1.0},
                      twin ? "the twin: u jumps across this pixel's block" : "u itself"});
    // Which one the folder's own sampleSeamless filtered by: its colour beside
    // a lookup with each candidate's steps. Where the seam is not, both agree.
    if (q.step != 5 || !twin) return;
    const std::string chosen =
        "in vec3 pModel; out vec4 outColor; uniform sampler2D tex1;\n"
        "void main() { vec2 uv = sphereTexCoordsLatLong(pModel);\n"
        "    vec4 yours = sampleSeamless(tex1, uv);\n"
        "    vec2 twin = vec2(fract(uv.x + 0.5) - 0.5, uv.y);\n"
        "    vec4 byU = textureGrad(tex1, uv, dFdx(uv), dFdy(uv));\n"
        "    vec4 byTwin = textureGrad(tex1, uv, dFdx(twin), dFdy(twin));\n"
        "    outColor = vec4(distance(yours, byU), distance(yours, byTwin), 0.0, 2.0); }\n";
    glm::vec4 d;
    renderVarying(f, q, chosen).get(q.x, q.y, &d.x, 4);
    const char* which = d.y < 1e-3f && d.y < d.x   ? "the twin's, as it should here"
                        : d.x < 1e-3f && d.x < d.y ? "u's own: the level of the whole texture width"
                                                   : "neither candidate's";
    t.rows.push_back({"sampleSeamless's colour, off a lookup by u and by the twin",
                      {d.x, d.y},
                      std::string("it filtered by ") + which});
}

const bool registered = registerTraceExtra("03-mirror", whyMisses) && registerTraceExtra("04-diamond", whyMisses) &&
                        registerTraceExtra("02-faces", seamCandidates);

}  // namespace
}  // namespace texmap::inspector
