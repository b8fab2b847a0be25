// scene.h: one scene per TOML file (schema: docs/scene-format.md).
//
// loadScene() checks everything a renderer will rely on (types, ranges,
// names that refer to each other, unknown keys, which are usually typos) and
// throws Error as "file:line:column: message". It loads no image and makes
// no GL object; the renderer creates only what the scene names.
#pragma once
#include <glm/glm.hpp>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "framework/camera.h"
#include "framework/framebuffer.h"
#include "framework/texture.h"

namespace texmap {

struct SourcePos {
    int line = 0, column = 0;
};

struct TextureDesc {
    std::string name;                        // the sampler uniform it binds to
    std::string file;                        // resolved against the scene's folder; empty for procedural
    std::string procedural;                  // "checker", "uvgrid", "texelcode" or empty
    std::vector<std::string> cube;           // a cube map: six [[texture]] names, +x -x +y -y +z -z
    int width = 64, height = 64, cells = 8;  // procedural size and checker cells
    ImageRows rows = ImageRows::AsStored;
    Sampler sampler;
    SourcePos pos;
};

struct ObjectDesc {
    std::string mesh;
    glm::mat4 model2world{1.0f};
    std::vector<std::string> textures;  // names from [[texture]], bound to units 0, 1, ...
    glm::mat3 texMatrix{1.0f};          // uv_scale then uv_offset, applied to texture coordinates
};

// A picture hung in the world: corner `origin`, unit axes x (right) and y
// (down, as in images), size width by height. picture2world = T R S.
struct PictureDesc {
    std::string name, texture;
    glm::vec3 origin{0}, axisX{1, 0, 0}, axisY{0, -1, 0};
    float width = 1, height = 1;
    SourcePos pos;  // of its [[picture]] header
    glm::mat4 picture2world() const;
    glm::mat4 world2picture() const;
};

struct Light {
    glm::vec3 position{5, 5, 5}, color{1, 1, 1};
};

struct Param {
    double value = 0;
    SourcePos pos;
};

struct Scene {
    std::string path;
    std::string lab;  // the lab this scene belongs to, e.g. "01-filters" (may be empty)
    int width = 256, height = 256;
    ColorFormat format = ColorFormat::RGBA8;
    bool depth = false;  // derived: true when any object is not the flat square
    int step = 0;        // lecture step to show; 0 means the lab's last step
    glm::vec4 background{0, 0, 0, 1};
    Camera camera;
    bool hasCamera = false;  // without one, objects are drawn in clip space (the lecture's square)
    std::vector<TextureDesc> textures;
    std::vector<ObjectDesc> objects;
    std::vector<PictureDesc> pictures;
    std::optional<Light> light;
    std::map<std::string, Param> params;

    const TextureDesc* texture(const std::string& name) const;
    double param(const std::string& name, double fallback) const;
};

Scene loadScene(const std::string& path);
Scene parseScene(const std::string& text, const std::string& path);  // path for messages and relative files

GLenum parseFilter(const std::string& name, bool minFilter);  // "nearest", "linear_mipmap_linear", ...
GLenum parseWrap(const std::string& name);                    // "repeat", "mirrored_repeat", ...
const char* filterName(GLenum filter);                        // throws Error for a value that is no filter
const char* wrapName(GLenum wrap);

}  // namespace texmap
