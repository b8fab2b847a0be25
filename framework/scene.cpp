#include "framework/scene.h"

#include <toml++/toml.h>

#include <cstdio>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>
#include <set>

#include "framework/error.h"
#include "framework/files.h"
#include "framework/mesh.h"
#include "framework/procedural.h"
#include "framework/program.h"
#include "framework/toml_reader.h"

namespace texmap {
namespace {

glm::mat4 readTransform(TomlReader& r) {
    glm::vec3 t = r.vec<3>("translate", glm::vec3(0));
    glm::vec4 rot = r.vec<4>("rotate", glm::vec4(0, 0, 1, 0));  // degrees, then axis
    glm::vec3 s = r.vec<3>("scale", glm::vec3(1));
    glm::vec3 axis(rot.y, rot.z, rot.w);
    if (rot.x != 0 && glm::length(axis) < 1e-6f) r.failHere("rotate needs a non-zero axis");
    if (s.x == 0 || s.y == 0 || s.z == 0) r.failHere("scale must not be zero (the normals would be undefined)");
    glm::mat4 m = glm::translate(glm::mat4(1), t);
    if (rot.x != 0) m = glm::rotate(m, glm::radians(rot.x), glm::normalize(axis));
    return glm::scale(m, s);
}

}  // namespace

GLenum parseFilter(const std::string& n, bool minFilter) {
    if (n == "nearest") return GL_NEAREST;
    if (n == "linear") return GL_LINEAR;
    if (minFilter) {
        if (n == "nearest_mipmap_nearest") return GL_NEAREST_MIPMAP_NEAREST;
        if (n == "linear_mipmap_nearest") return GL_LINEAR_MIPMAP_NEAREST;
        if (n == "nearest_mipmap_linear") return GL_NEAREST_MIPMAP_LINEAR;
        if (n == "linear_mipmap_linear") return GL_LINEAR_MIPMAP_LINEAR;
    }
    throw Error(
        std::string("unknown ") + (minFilter ? "min" : "mag") + " filter '" + n + "'" +
        (minFilter ? " (nearest, linear, or {nearest,linear}_mipmap_{nearest,linear})" : " (nearest or linear)"));
}

GLenum parseWrap(const std::string& n) {
    if (n == "repeat") return GL_REPEAT;
    if (n == "mirrored_repeat") return GL_MIRRORED_REPEAT;
    if (n == "clamp_to_edge") return GL_CLAMP_TO_EDGE;
    if (n == "clamp_to_border") return GL_CLAMP_TO_BORDER;
    throw Error("unknown wrap mode '" + n + "' (repeat, mirrored_repeat, clamp_to_edge, clamp_to_border)");
}

const char* filterName(GLenum f) {
    switch (f) {
        case GL_NEAREST:
            return "nearest";
        case GL_LINEAR:
            return "linear";
        case GL_NEAREST_MIPMAP_NEAREST:
            return "nearest_mipmap_nearest";
        case GL_LINEAR_MIPMAP_NEAREST:
            return "linear_mipmap_nearest";
        case GL_NEAREST_MIPMAP_LINEAR:
            return "nearest_mipmap_linear";
        case GL_LINEAR_MIPMAP_LINEAR:
            return "linear_mipmap_linear";
        default:
            throw Error("filterName: " + std::to_string(f) + " is no texture filter");
    }
}

const char* wrapName(GLenum w) {
    switch (w) {
        case GL_MIRRORED_REPEAT:
            return "mirrored_repeat";
        case GL_CLAMP_TO_EDGE:
            return "clamp_to_edge";
        case GL_CLAMP_TO_BORDER:
            return "clamp_to_border";
        default:
            return "repeat";
    }
}

glm::mat4 PictureDesc::picture2world() const {
    glm::mat4 T = glm::translate(glm::mat4(1), origin);
    glm::vec3 z = glm::normalize(glm::cross(axisX, axisY));
    glm::mat4 R(glm::vec4(axisX, 0), glm::vec4(axisY, 0), glm::vec4(z, 0), glm::vec4(0, 0, 0, 1));
    glm::mat4 S = glm::scale(glm::mat4(1), glm::vec3(width, height, 1));
    return T * R * S;
}

glm::mat4 PictureDesc::world2picture() const {
    return glm::inverse(picture2world());
}

const TextureDesc* Scene::texture(const std::string& name) const {
    for (const auto& t : textures)
        if (t.name == name) return &t;
    return nullptr;
}

double Scene::param(const std::string& name, double fallback) const {
    auto it = params.find(name);
    return it == params.end() ? fallback : it->second.value;
}

namespace {

// One function per table of a scene: each reads its keys and nothing else.
void readImage(const toml::table& table, const std::string& path, Scene& scene) {
    TomlReader r(table, path, "image.");
    scene.width = r.integer("width", scene.width, 1, 4096);
    scene.height = r.integer("height", scene.height, 1, 4096);
    scene.background = r.vec<4>("background", scene.background);
    scene.format = r.boolean("float", false) ? ColorFormat::RGBA32F : ColorFormat::RGBA8;
    scene.step = r.integer("step", 0, 0, 64);
    r.finish();
}

void readCamera(const toml::table& table, const std::string& path, Scene& scene) {
    TomlReader r(table, path, "camera.");
    Camera& c = scene.camera;
    c.eye = r.vec<3>("eye", c.eye);
    c.target = r.vec<3>("target", c.target);
    c.up = r.vec<3>("up", c.up);
    c.fovyDegrees = float(r.number("fovy", c.fovyDegrees, 1, 179));
    c.near = float(r.number("near", c.near, 1e-4, 1e4));
    c.far = float(r.number("far", c.far, 1e-3, 1e6));
    if (c.far <= c.near) r.failHere("camera.far must be larger than camera.near");
    if (glm::length(glm::cross(c.eye - c.target, c.up)) < 1e-6f)
        r.failHere("camera: eye, target and up must not be on one line");
    scene.hasCamera = true;
    r.finish();
}

void readTexture(const toml::table& table, const std::string& path, Scene& scene) {
    const std::filesystem::path folder = std::filesystem::path(path).parent_path();
    TomlReader r(table, path, "texture.");
    TextureDesc d;
    d.pos = {int(table.source().begin.line), int(table.source().begin.column)};
    d.name = r.string("name", "", true);
    std::string file = r.string("file", "");
    d.procedural = r.string("procedural", "");
    if (const toml::node* n = r.node("cube")) {
        const toml::array* a = n->as_array();
        if (!a || a->size() != 6) r.fail(*n, "texture.cube must name six [[texture]]s: +x, -x, +y, -y, +z, -z");
        for (const toml::node& e : *a) {
            std::optional<std::string> face = e.value<std::string>();
            if (!face) r.fail(e, "texture.cube must hold texture names");
            d.cube.push_back(*face);
        }
    }
    if (int(!file.empty()) + int(!d.procedural.empty()) + int(!d.cube.empty()) != 1)
        r.failHere("texture '" + d.name + "' needs exactly one of 'file', 'procedural' or 'cube'");
    if (!file.empty()) d.file = (folder / file).lexically_normal().string();
    if (!d.procedural.empty() && !findProcedural(d.procedural))
        r.fail(*r.node("procedural"), "unknown procedural texture '" + d.procedural + "' (" + proceduralNames() + ")");
    glm::vec2 size = r.vec<2>("size", glm::vec2(64));
    if (size.x < 1 || size.y < 1 || size.x > 4096 || size.y > 4096 || size != glm::floor(size))
        r.fail(*r.node("size"), "texture.size must be two whole numbers from 1 to 4096");
    d.width = int(size.x), d.height = int(size.y);
    d.cells = r.integer("cells", 8, 1, 4096);
    d.rows = r.boolean("flip", false) ? ImageRows::FlipToGL : ImageRows::AsStored;
    auto glEnum = [&](const char* key, auto parse, GLenum fallback) {
        const toml::node* n = r.node(key);
        if (!n) return fallback;
        if (!n->is_string()) r.fail(*n, std::string("texture.") + key + " must be a string");
        try {
            return parse(*n->value<std::string>());
        } catch (const Error& e) {
            r.fail(*n, e.what());
        }
    };
    Sampler& s = d.sampler;
    s.minFilter = glEnum(
        "min_filter", [](const std::string& v) { return parseFilter(v, true); }, s.minFilter);
    s.magFilter = glEnum(
        "mag_filter", [](const std::string& v) { return parseFilter(v, false); }, s.magFilter);
    s.wrapS = glEnum("wrap_s", parseWrap, s.wrapS);
    s.wrapT = glEnum("wrap_t", parseWrap, s.wrapT);
    s.border = r.vec<4>("border", s.border);
    s.anisotropy = float(r.number("anisotropy", 1, 1, 16));
    s.lodBias = float(r.number("lod_bias", 0, -16, 16));
    if (scene.texture(d.name)) r.failHere("texture '" + d.name + "' is declared twice");
    r.finish();
    scene.textures.push_back(d);
}

// After every [[texture]]: a cube map's faces may be declared after it.
void checkCubeFaces(const std::string& path, const Scene& scene) {
    for (const TextureDesc& d : scene.textures)
        for (const std::string& face : d.cube) {
            const TextureDesc* f = scene.texture(face);
            if (!f || !f->cube.empty() || (findProcedural(f->procedural) && findProcedural(f->procedural)->ownLevels) ||
                f->rows != ImageRows::AsStored)
                throw Error(where(path, d.pos.line, d.pos.column) + "texture '" + d.name + "': cube face '" + face +
                            "' must be a [[texture]] with a file, or a checker or uvgrid, with flip = false");
        }
}

void readObject(const toml::table& table, const std::string& path, Scene& scene) {
    TomlReader r(table, path, "object.");
    ObjectDesc o;
    o.mesh = r.string("mesh", "", true);
    if (!isMeshName(o.mesh)) r.fail(*r.node("mesh"), "unknown mesh '" + o.mesh + "' (" + meshNameList() + ")");
    o.model2world = readTransform(r);
    glm::vec2 uvScale = r.vec<2>("uv_scale", glm::vec2(1)), uvOffset = r.vec<2>("uv_offset", glm::vec2(0));
    o.texMatrix = glm::mat3(glm::vec3(uvScale.x, 0, 0), glm::vec3(0, uvScale.y, 0), glm::vec3(uvOffset, 1));
    if (const toml::node* n = r.node("textures")) {
        const toml::array* a = n->as_array();
        if (!a) r.fail(*n, "object.textures must be an array of texture names");
        for (const toml::node& e : *a) {
            std::optional<std::string> name = e.value<std::string>();
            if (!name || !scene.texture(*name))
                r.fail(e, (name ? "object.textures: no [[texture]] named '" + *name + "'"
                                : std::string("object.textures must hold texture names")));
            o.textures.push_back(*name);
        }
    }
    r.finish();
    if (o.mesh != "square") scene.depth = true;
    scene.objects.push_back(o);
}

void readPicture(const toml::table& table, const std::string& path, Scene& scene) {
    TomlReader r(table, path, "picture.");
    PictureDesc p;
    p.name = r.string("name", "picture");
    p.pos = {int(table.source().begin.line), int(table.source().begin.column)};
    p.texture = r.string("texture", "", true);
    if (!scene.texture(p.texture))
        r.fail(*r.node("texture"), "picture.texture: no [[texture]] named '" + p.texture + "'");
    if (!scene.texture(p.texture)->cube.empty())
        r.fail(*r.node("texture"), "picture.texture: '" + p.texture + "' is a cube map; a picture shows a 2D texture");
    p.origin = r.vec<3>("origin", p.origin);
    p.axisX = r.vec<3>("axis_x", p.axisX);
    p.axisY = r.vec<3>("axis_y", p.axisY);
    p.width = float(r.number("width", 1, 1e-6, 1e6));
    p.height = float(r.number("height", 1, 1e-6, 1e6));
    if (std::abs(glm::length(p.axisX) - 1) > 1e-3f || std::abs(glm::length(p.axisY) - 1) > 1e-3f ||
        std::abs(glm::dot(p.axisX, p.axisY)) > 1e-3f)
        r.failHere("picture axes axis_x and axis_y must be unit length and perpendicular");
    r.finish();
    scene.pictures.push_back(p);
}

void readLight(const toml::table& table, const std::string& path, Scene& scene) {
    TomlReader r(table, path, "light.");
    Light l;
    l.position = r.vec<3>("position", l.position);
    l.color = r.vec<3>("color", l.color);
    r.finish();
    scene.light = l;
}

// [params]: any name (the lab says which it knows), a finite number each.
void readParams(const toml::table& table, const std::string& path, Scene& scene) {
    for (auto&& [key, value] : table) {
        std::optional<double> v = value.value<double>();
        if (!v || value.is_boolean() || !std::isfinite(*v))
            TomlReader(table, path, "").fail(value, "params." + std::string(key.str()) + " must be a finite number");
        scene.params[std::string(key.str())] = {*v, {int(value.source().begin.line), int(value.source().begin.column)}};
    }
}

}  // namespace

Scene parseScene(const std::string& text, const std::string& path) {
    const toml::table root = parseToml(text, path);
    Scene scene;
    scene.path = path;
    TomlReader top(root, path, "");
    scene.lab = top.string("lab", "");
    if (const toml::table* t = top.subtable("image")) readImage(*t, path, scene);
    if (const toml::table* t = top.subtable("camera")) readCamera(*t, path, scene);
    for (const toml::table* t : top.tables("texture")) readTexture(*t, path, scene);
    checkCubeFaces(path, scene);
    for (const toml::table* t : top.tables("object")) readObject(*t, path, scene);
    for (const toml::table* t : top.tables("picture")) readPicture(*t, path, scene);
    if (const toml::table* t = top.subtable("light")) readLight(*t, path, scene);
    if (const toml::table* t = top.subtable("params")) readParams(*t, path, scene);
    top.finish();
    if (scene.objects.empty()) top.failHere("a scene needs at least one [[object]]");
    return scene;
}

Scene loadScene(const std::string& path) {
    return parseScene(readTextFile(path, 1 << 20), path);
}

}  // namespace texmap
