// inspect_parts.h: what the inspector's labs share (inspect.h): the
// student's or the solution's functions called through their probes, the
// rows of its table, and the G-buffers a trace starts from.
#pragma once
#include <functional>
#include <glm/glm.hpp>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "autograder/inspect.h"
#include "autograder/probe.h"
#include "framework/image.h"
#include "framework/inspection.h"
#include "framework/lab.h"
#include "framework/renderer.h"

namespace texmap::inspector {

inline const double kDegrees = 180.0 / 3.14159265358979323846;

// One folder's functions (the student's, or the solution's), each called
// through the probe of its function test; what it compiles is kept in the
// caller's cache where there is one, by the folder's text, else until it goes.
class Functions {
  public:
    Functions(const Lab& lab, std::string dir, InspectorCache* cache);
    ~Functions();

    // `bind` in place of the suite's own: the textures the inputs' samplers read.
    std::vector<Outputs> run(const std::string& suiteLab, const std::string& name,
                             const std::vector<std::vector<Value>>& inputs,
                             const std::function<std::shared_ptr<void>(Program&)>& bind = nullptr);
    // A program by what it is made of, compiled at its first use.
    Program& program(const std::string& key, const std::function<Program()>& compile);
    // The request's scene, its textures loaded once for every render of this trace.
    SceneRenderer& renderer(const InspectRequest& q);
    const Lab& lab() const { return lab_; }
    const std::string& dir() const { return dir_; }
    Outputs call(const std::string& name, const std::vector<Value>& in) { return run(labOf(name), name, {in})[0]; }
    float f(const std::string& name, const std::vector<Value>& in) { return float(call(name, in)[0]); }
    glm::vec3 v3(const std::string& name, const std::vector<Value>& in) {
        Outputs o = call(name, in);
        return glm::vec3(float(o[0]), float(o[1]), float(o[2]));
    }
    // A matrix function, through its "...Applied" suite: the columns are
    // the matrix applied to the four unit vectors.
    glm::mat4 matrix(const std::string& name, std::vector<Value> in) {
        std::vector<std::vector<Value>> columns;
        for (int c = 0; c < 4; ++c) {
            glm::vec4 e(0);
            e[c] = 1;
            columns.push_back(in), columns.back().push_back(e);
        }
        std::vector<Outputs> out = run(labOf(name), name, columns);
        glm::mat4 m;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) m[c][r] = float(out[size_t(c)][size_t(r)]);
        return m;
    }
    // The first of `s` that the student's nearer() keeps, folding as
    // lab.frag does from best = -1; -1 where it keeps none.
    int nearest(const std::vector<float>& s, float& best) {
        best = -1;
        int seen = -1;
        for (size_t k = 0; k < s.size(); ++k)
            if (call("nearer", {s[k], best})[0] != 0) best = s[k], seen = int(k);
        return seen;
    }

  private:
    // Lab 4 calls lab 3's functions from the student's lab 3 file, as it does.
    std::string labOf(const std::string& name) const {
        return lab_.id == "04-diamond" && !findFunctionSuite("04-diamond", name) ? "03-mirror" : lab_.id;
    }
    const Lab& lab_;
    std::string dir_, sources_;
    InspectorCache own_, *cache_;
    std::unique_ptr<SceneRenderer> renderer_;
    const Scene* rendered_ = nullptr;
};

// A row of the inspector's table, before the student's and the solution's
// rows are set side by side by name.
struct Row {
    std::string name;
    std::vector<double> values;
    std::string note;
};
using Rows = std::vector<Row>;

inline std::vector<double> values(glm::vec3 v) {
    return {v.x, v.y, v.z};
}
inline std::vector<double> values(glm::vec2 v) {
    return {v.x, v.y};
}

// A lab's trace of one pixel: its rows, the checks of the student's values,
// the segments to draw. `covered` false: the object is not at that pixel.
struct Traced {
    bool covered = true;
    Rows rows;
    std::vector<InspectedCheck> checks;
    std::vector<InspectedSegment> segments;
};

InspectedCheck unitCheck(const std::string& name, glm::vec3 v);
double angle(glm::vec3 a, glm::vec3 b);  // between a and b, in degrees

// The scene drawn at the pixel's step with the lab's vertex stage and this
// fragment `main` after the lab's and the folder's function files, into a
// float target: what the rasterizer interpolated (alpha 2 where covered),
// or any expression of it, derivatives included.
// `step`: the one drawn (-1: the request's); what it binds follows it.
Image renderVarying(Functions& f, const InspectRequest& q, const std::string& main, int step = -1);

// Where the scene's object covers the pixel: the point and the normal the
// rasterizer interpolated there, in model space (labs 3 and 4).
struct Surface {
    bool covered = false;
    glm::vec3 p{0}, nModel{0};
};
Surface surfaceAt(Functions& f, const InspectRequest& q);

// Rows that would state a task's answer (the lecture's seam candidates,
// why a ray misses a picture) come only from the instructor's repository:
// autograder/reference/ registers them, and a student copy has none.
using TraceExtra = std::function<void(Functions& f, const InspectRequest& q, Traced& t)>;
bool registerTraceExtra(const std::string& lab, TraceExtra extra);
void addTraceExtras(Functions& f, const InspectRequest& q, Traced& t);

// The row of this name, or null.
Row* findRow(Rows& rows, const std::string& name);

Traced traceMirror(Functions& f, const InspectRequest& q);   // lab 3
Traced traceStone(Functions& f, const InspectRequest& q);    // lab 4
Traced traceFilters(Functions& f, const InspectRequest& q);  // lab 1
Traced traceFaces(Functions& f, const InspectRequest& q);    // lab 2

}  // namespace texmap::inspector
