// renderer.h: draws a scene with a lab's program. It creates only what the
// scene names: the meshes its objects use, the textures its objects and
// pictures use, a mip chain only for a mipmapped min filter, a depth buffer
// only for solid meshes.
//
// Uniforms every lab program may declare (set only where active):
//   mat4 model2world, world2eye, eye2clip; mat3 normal2world, texMatrix;
//   vec3 eyeWorld, lightWorld, lightColor; vec2 viewportSize;
//   per texture NAME: sampler2D NAME, ivec2 NAMEWrap (GL_REPEAT, ... as ints),
//   ivec2 NAMEFilter (min, mag), vec4 NAMEBorder, float NAMELodBias,
//   int NAMELevels (mip levels that exist: 1 unless the min filter uses mipmaps);
//   per lab parameter: float NAME (a scene's [params] may set only these).
// The step is no uniform: each step is its own program (lab.h, definesFor),
// and defines(step) says which one this scene needs now.
#pragma once
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "framework/camera.h"
#include "framework/framebuffer.h"
#include "framework/lab.h"
#include "framework/mesh.h"
#include "framework/scene.h"
#include "framework/texture.h"

namespace texmap {

struct RenderStats {
    int meshes = 0;      // meshes built
    int textures = 0;    // textures created
    int mipChains = 0;   // textures with more than one level
    bool depth = false;  // depth buffer and test in use
};

class SceneRenderer {
  public:
    // Needs a current GL context. Loads the scene's images (Error naming the
    // scene line of a texture whose file is bad).
    SceneRenderer(const Scene& scene, const Lab& lab);
    ~SceneRenderer();
    SceneRenderer(const SceneRenderer&) = delete;
    SceneRenderer& operator=(const SceneRenderer&) = delete;
    // What the program for `step` is compiled with, for this scene as it is now.
    std::string defines(int step) const;
    // Draws into the bound framebuffer, `width` x `height` pixels, with the
    // program compiled for defines(step).
    void draw(Program& program, int step, const Camera& camera, int width, int height);
    void draw(ProgramCache& programs, int step, const Camera& camera, int width, int height);
    // Changes a texture's sampler (the window's menus do this).
    void setSampler(const std::string& texture, const Sampler& sampler);
    Sampler sampler(const std::string& texture) const;
    // A 2D texture the scene made, null for none (the window's room, the inspector).
    const Texture* texture(const std::string& name) const;
    std::map<std::string, float>& params() { return params_; }
    const RenderStats& stats() const { return stats_; }
    const Scene& scene() const { return scene_; }

  private:
    struct TextureSlot {
        Texture texture;
        Sampler sampler;
    };
    const Scene& scene_;
    const Lab& lab_;
    std::map<std::string, std::unique_ptr<Mesh>> meshes_;
    std::map<std::string, TextureSlot> textures_;
    std::map<std::string, float> params_;
    RenderStats stats_;
    // The sampler object of textures a step reads only with texelFetch.
    std::unique_ptr<SamplerObject> canonical_;
};

// The image of a file or checker/uvgrid texture, as the renderer uploads it;
// a bad file is reported at the [[texture]] that names it.
Image loadTextureImage(const Scene& scene, const TextureDesc& texture);

// What SceneRenderer::defines(step) gives for this scene before anything
// changes it, without loading an image or making a GL object.
std::string sceneDefines(const Scene& scene, const Lab& lab, int step);

// The benchmarks' frame time: the median over `frames` frames (after
// `warmup`) of one draw of `step` into `target`, then `also` (the window's
// extras), then glFinish, in milliseconds.
double medianFrameMs(SceneRenderer& renderer, ProgramCache& programs, int step, const Camera& camera,
                     Framebuffer& target, int frames, int warmup, const std::function<void()>& also = {});

// The image a scene renders to, headlessly, top row first: RGBA8, or RGBA32F
// when the scene asks for a float target. Needs a current context.
Image renderScene(const Scene& scene, const Lab& lab, ProgramCache& programs, int step, RenderStats* stats = nullptr);

}  // namespace texmap
