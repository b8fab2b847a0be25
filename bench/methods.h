// methods.h: the filtering methods lab 1 teaches, each drawn two ways: by
// the hardware sampler (step 1, texture()) and by the solution's own
// sampler in GLSL (step 5, texelFetch only), plus anisotropic filtering
// (hardware only: the lab does not write it) and supersampled trilinear
// (k x k samples a pixel, averaged on the GPU).
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bench/view.h"
#include "framework/framebuffer.h"
#include "framework/lab.h"
#include "framework/renderer.h"

namespace texmap::bench {

enum class Path { Hardware, Shader };

struct Method {
    std::string name;  // as the report shows it: "LINEAR_MIPMAP_LINEAR", "aniso 4x", "trilinear 2x2"
    Path path = Path::Hardware;
    Sampler sampler;
    int supersample = 1;  // k: k x k samples a pixel
};

const char* pathName(Path path);  // "hardware", "shader"

// Every method, in the report's order. Anisotropic ones only where the
// context offers the extension (the others are the same everywhere).
std::vector<Method> filterMethods(bool anisotropy);

// Texels a method reads per pixel by the rules of GL 4.6 section 8.14 and
// EXT_texture_filter_anisotropic (N probes of the trilinear footprint), the
// mean over the pixels `view` measures: a cost no machine changes.
double fetchesPerPixel(const Method& m, const PlaneView& view, int texW, int texH);

struct FrameTimes {
    double ms = 0;     // median wall time per frame, glFinish included
    double gpuMs = 0;  // median GL_TIME_ELAPSED per frame; 0 where the query gives nothing
};

// Times `frame` (one whole frame's GL calls): `frames` after `warmup`, or
// fewer (never under 5) once `budget` seconds have gone by; each frame ends
// with glFinish and is also timed by GL_TIME_ELAPSED.
FrameTimes timeFrames(const std::function<void()>& frame, int warmup, int frames, double budget);

// Draws one scene (its first texture is `tex1`) by any method, into an
// RGBA32F target so that rounding to 8 bits adds no error of its own.
// Needs a current context.
class MethodRunner {
  public:
    MethodRunner(Scene& scene, const Lab& lab, ProgramCache& programs);
    ~MethodRunner();
    MethodRunner(const MethodRunner&) = delete;
    MethodRunner& operator=(const MethodRunner&) = delete;
    // One frame, read back (row 0 at the top).
    Image render(const Method& m);
    // Frames after `warmup`: `frames` of them, or fewer (never under 5) once
    // `budget` seconds have gone by.
    FrameTimes time(const Method& m, int warmup, int frames, double budget);
    SceneRenderer& renderer() { return renderer_; }

  private:
    void frame(const Method& m);
    Scene& scene_;
    ProgramCache& programs_;
    SceneRenderer renderer_;
    Framebuffer target_;
    std::unique_ptr<Framebuffer> big_;  // the supersampled target, k times the size
    Program resolve_;
    unsigned vao_ = 0;
};

}  // namespace texmap::bench
