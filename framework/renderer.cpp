#include "framework/renderer.h"

#include <algorithm>
#include <chrono>
#include <glm/gtc/matrix_inverse.hpp>

#include "framework/error.h"
#include "framework/framebuffer.h"
#include "framework/lecture_calls.h"
#include "framework/procedural.h"
#include "framework/stats.h"

namespace texmap {

Image loadTextureImage(const Scene& scene, const TextureDesc& d) {
    try {
        if (const ProceduralTexture* p = findProcedural(d.procedural)) return p->make(d.width, d.height, d.cells)[0];
        return loadImage(d.file);
    } catch (const Error& e) {
        throw Error(where(scene.path, d.pos.line, d.pos.column) + "texture '" + d.name + "': " + e.what());
    }
}

SceneRenderer::SceneRenderer(const Scene& scene, const Lab& lab) : scene_(scene), lab_(lab) {
    auto useTexture = [&](const std::string& name) {
        if (textures_.count(name)) return;
        const TextureDesc& d = *scene.texture(name);
        Texture t;
        if (!d.cube.empty()) {
            std::vector<Image> faces;
            for (const std::string& face : d.cube) faces.push_back(loadTextureImage(scene, *scene.texture(face)));
            try {
                t = createCubeMap(faces, d.sampler);
            } catch (const Error& e) {
                throw Error(where(scene.path, d.pos.line, d.pos.column) + "texture '" + d.name + "': " + e.what());
            }
        } else {
            const ProceduralTexture* p = findProcedural(d.procedural);
            t = p && p->ownLevels ? createTexture(p->make(d.width, d.height, d.cells), d.rows, d.sampler)
                                  : createTexture(loadTextureImage(scene, d), d.rows, d.sampler);
        }
        stats_.textures++;
        if (t.levels() > 1) stats_.mipChains++;
        textures_.emplace(name, TextureSlot{std::move(t), d.sampler});
    };
    for (const ObjectDesc& o : scene.objects) {
        if (!meshes_.count(o.mesh)) meshes_[o.mesh] = std::make_unique<Mesh>(makeMesh(o.mesh)), stats_.meshes++;
        for (const auto& name : o.textures) useTexture(name);
    }
    for (const PictureDesc& p : scene.pictures) useTexture(p.texture);
    for (const LabParam& p : lab.params) params_[p.name] = p.value;
    for (const auto& [name, param] : scene.params) {
        auto known = std::find_if(lab.params.begin(), lab.params.end(),
                                  [&name = name](const LabParam& p) { return p.name == name; });
        std::string where_ = where(scene.path, param.pos.line, param.pos.column);
        if (known == lab.params.end()) {
            std::string names;
            for (const LabParam& p : lab.params) names += " " + p.name;
            throw Error(where_ + "lab " + lab.id + " has no parameter '" + name + "' (it has:" + names + ")");
        }
        if (param.value < known->lo || param.value > known->hi)
            throw Error(where_ + "params." + name + " must be between " + std::to_string(known->lo) + " and " +
                        std::to_string(known->hi));
        params_[name] = float(param.value);
    }
    stats_.depth = scene.depth;
    // Nearest on whatever levels the texture has: texelFetch reads any of
    // them, and no filter or wrap of the scene's can change what it reads.
    Sampler canonical;
    canonical.minFilter = GL_NEAREST_MIPMAP_NEAREST, canonical.magFilter = GL_NEAREST;
    canonical.wrapS = canonical.wrapT = GL_CLAMP_TO_EDGE;
    canonical_ = std::make_unique<SamplerObject>(canonical);
}

SceneRenderer::~SceneRenderer() = default;

std::string sceneDefines(const Scene& scene, const Lab& lab, int step) {
    std::map<std::string, float> params;
    for (const LabParam& p : lab.params) params[p.name] = p.value;
    for (const auto& [name, param] : scene.params) params[name] = float(param.value);
    Specialization s;
    s.step = step, s.scene = &scene, s.params = &params;
    // Only the textures the renderer would create: those an object or a picture uses.
    s.sampler = [&scene](const std::string& name) -> const Sampler* {
        bool used = false;
        for (const ObjectDesc& o : scene.objects)
            used |= std::find(o.textures.begin(), o.textures.end(), name) != o.textures.end();
        for (const PictureDesc& p : scene.pictures) used |= p.texture == name;
        const TextureDesc* t = used ? scene.texture(name) : nullptr;
        return t ? &t->sampler : nullptr;
    };
    return lab.definesFor(s);
}

std::string SceneRenderer::defines(int step) const {
    Specialization s;
    s.step = step, s.scene = &scene_, s.params = &params_;
    s.sampler = [this](const std::string& name) -> const Sampler* {
        auto it = textures_.find(name);
        return it == textures_.end() ? nullptr : &it->second.sampler;
    };
    return lab_.definesFor(s);
}

void SceneRenderer::draw(ProgramCache& programs, int step, const Camera& camera, int width, int height) {
    draw(programs.get(defines(step)), step, camera, width, height);
}

void SceneRenderer::setSampler(const std::string& name, const Sampler& sampler) {
    auto it = textures_.find(name);
    if (it == textures_.end() || it->second.texture.target() != GL_TEXTURE_2D) return;  // a cube map keeps its own
    it->second.sampler = sampler;
    applySampler(it->second.texture, sampler);  // may build the mip chain now
    stats_.mipChains = 0;
    for (const auto& [ignored, slot] : textures_) stats_.mipChains += slot.texture.levels() > 1;
}

const Texture* SceneRenderer::texture(const std::string& name) const {
    auto it = textures_.find(name);
    return it == textures_.end() || it->second.texture.target() != GL_TEXTURE_2D ? nullptr : &it->second.texture;
}

Sampler SceneRenderer::sampler(const std::string& name) const {
    auto it = textures_.find(name);
    return it == textures_.end() ? Sampler{} : it->second.sampler;
}

void SceneRenderer::draw(Program& program, int step, const Camera& camera, int width, int height) {
    const glm::vec4& bg = scene_.background;
    glClearColor(bg.r, bg.g, bg.b, bg.a);
    glClear(GL_COLOR_BUFFER_BIT | (scene_.depth ? GL_DEPTH_BUFFER_BIT : 0));
    scene_.depth ? glEnable(GL_DEPTH_TEST) : glDisable(GL_DEPTH_TEST);
    program.use();
    // Without a [camera] the lecture's square is drawn straight in clip space.
    glm::mat4 world2eye(1), eye2clip(1);
    if (scene_.hasCamera) {
        world2eye = camera.world2eye();
        eye2clip = camera.eye2clip(float(width) / float(height));
    }
    program.setIfActive("world2eye", world2eye);
    program.setIfActive("eye2clip", eye2clip);
    program.setIfActive("eyeWorld", glm::vec3(glm::inverse(world2eye)[3]));
    program.setIfActive("viewportSize", glm::vec2(width, height));
    // A cached program keeps its uniforms between scenes: without a light,
    // black, or the last scene's light would still shine.
    program.setIfActive("lightWorld", scene_.light ? scene_.light->position : glm::vec3(0));
    program.setIfActive("lightColor", scene_.light ? scene_.light->color : glm::vec3(0));
    for (const auto& [name, value] : params_) program.setIfActive(name.c_str(), value);
    for (const ObjectDesc& object : scene_.objects) {
        program.setIfActive("model2world", object.model2world);
        program.setIfActive("texMatrix", object.texMatrix);
        program.setIfActive("normal2world", glm::inverseTranspose(glm::mat3(object.model2world)));
        // The picture's texture is bound after the object's own, on the next unit.
        std::vector<std::string> names = object.textures;
        for (const PictureDesc& p : scene_.pictures) names.push_back(p.texture);
        for (size_t unit = 0; unit < names.size(); ++unit) {
            const std::string& name = names[unit];
            TextureSlot& slot = textures_.at(name);
            const GLuint sampler = lab_.samplesWithHardware(step, name) ? 0 : canonical_->id();
            bindToUnit(GLuint(unit), slot.texture.id(), sampler, program.uniform(name.c_str(), false), name.c_str(),
                       slot.texture.target());
            const Sampler& s = slot.sampler;
            program.setIfActive((name + "Wrap").c_str(), glm::ivec2(int(s.wrapS), int(s.wrapT)));
            program.setIfActive((name + "Filter").c_str(), glm::ivec2(int(s.minFilter), int(s.magFilter)));
            program.setIfActive((name + "Border").c_str(), s.border);
            program.setIfActive((name + "LodBias").c_str(), s.lodBias);
            program.setIfActive((name + "Levels").c_str(), slot.texture.levels());
        }
        if (lab_.setUniforms) lab_.setUniforms(program, DrawState{scene_, object, world2eye, eye2clip, step});
        meshes_.at(object.mesh)->draw();
    }
    // Leave no sampler object behind for whoever binds these units next.
    for (GLuint unit = 0; unit < 8; ++unit) glBindSampler(unit, 0);
    glActiveTexture(GL_TEXTURE0);
    TEXMAP_GL_CHECK();
}

double medianFrameMs(SceneRenderer& renderer, ProgramCache& programs, int step, const Camera& camera,
                     Framebuffer& target, int frames, int warmup, const std::function<void()>& also) {
    std::vector<double> ms;
    for (int i = 0; i < warmup + frames; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        target.bind();
        renderer.draw(programs, step, camera, target.width(), target.height());
        if (also) also();
        glFinish();
        if (kWebGl) {
            // A browser's glFinish returns before the GPU process has drawn:
            // reading a pixel back waits for it.
            GLubyte pixel[4];
            glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
        }
        if (i >= warmup)
            ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    return median(ms);
}

Image renderScene(const Scene& scene, const Lab& lab, ProgramCache& programs, int step, RenderStats* stats) {
    SceneRenderer renderer(scene, lab);
    Framebuffer target(scene.width, scene.height, scene.format, scene.depth);
    target.bind();
    renderer.draw(programs, step, scene.camera, scene.width, scene.height);
    if (stats) *stats = renderer.stats();
    return target.read();
}

}  // namespace texmap
