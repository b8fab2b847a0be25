#include "framework/texture.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

#include "framework/error.h"
#include "framework/lecture_calls.h"

namespace texmap {

bool usesMipmaps(GLenum f) {
    return f == GL_NEAREST_MIPMAP_NEAREST || f == GL_LINEAR_MIPMAP_NEAREST || f == GL_NEAREST_MIPMAP_LINEAR ||
           f == GL_LINEAR_MIPMAP_LINEAR;
}

Texture::Texture(int width, int height) : width_(width), height_(height), levels_(1) {
    id_ = createTexture2D();
}

Texture::~Texture() {
    if (id_) glDeleteTextures(1, &id_);
}

Texture::Texture(Texture&& o) noexcept {
    *this = std::move(o);
}

Texture& Texture::operator=(Texture&& o) noexcept {
    if (this != &o) {
        if (id_) glDeleteTextures(1, &id_);
        id_ = std::exchange(o.id_, 0);
        width_ = o.width_, height_ = o.height_, levels_ = o.levels_, isFloat_ = o.isFloat_, target_ = o.target_;
    }
    return *this;
}

// What glTexImage2D is given: the floats themselves, or 8-bit values.
static std::vector<unsigned char> bytesOf(const Image& rgba) {
    if (rgba.isFloat) {
        std::vector<unsigned char> bytes(rgba.pixels.size() * sizeof(float));
        std::memcpy(bytes.data(), rgba.pixels.data(), bytes.size());
        return bytes;
    }
    std::vector<unsigned char> bytes(rgba.pixels.size());
    for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = floatToUnorm8(rgba.pixels[i]);
    return bytes;
}

Texture createTexture(const Image& image, ImageRows rows, const Sampler& sampler) {
    return createTexture(std::vector<Image>{image}, rows, sampler);
}

Texture createTexture(const std::vector<Image>& levels, ImageRows rows, const Sampler& sampler) {
    Texture texture(levels.at(0).width, levels.at(0).height);
    texture.isFloat_ = levels[0].isFloat;
    for (size_t level = 0; level < levels.size(); ++level) {
        Image rgba = toRGBA(levels[level]);
        if (rows == ImageRows::FlipToGL) rgba = flipRows(rgba);
        rgba.isFloat = texture.isFloat_;  // every level in level 0's format
        uploadTexels(GLint(level), texture.isFloat_, rgba.width, rgba.height, bytesOf(rgba).data());
    }
    texture.levels_ = int(levels.size());
    // The levels that exist and no more, so the texture is complete under any
    // min filter, the renderer's canonical sampler object's included.
    setMaxLevel(int(levels.size()) - 1);
    applySampler(texture, sampler);
    TEXMAP_GL_CHECK();
    return texture;
}

// The cube map's own calls, here rather than in lecture_calls.cpp: the
// lecture's section 1.1 has no cube maps; lab 3 shows what one is.
Texture createCubeMap(const std::vector<Image>& faces, const Sampler& sampler) {
    if (faces.size() != 6) throw Error("a cube map needs six faces");
    const int size = faces[0].width;
    static const char* const kFaces[6] = {"+x", "-x", "+y", "-y", "+z", "-z"};
    for (size_t k = 0; k < 6; ++k)
        if (faces[k].width != size || faces[k].height != size)
            throw Error(std::string("a cube map's six faces must be square and of one size: face ") + kFaces[k] +
                        " is " + std::to_string(faces[k].width) + "x" + std::to_string(faces[k].height) + ", face +x " +
                        std::to_string(size) + "x" + std::to_string(faces[0].height));
    Texture texture;
    texture.target_ = GL_TEXTURE_CUBE_MAP, texture.width_ = texture.height_ = size, texture.levels_ = 1;
    glGenTextures(1, &texture.id_);
    glBindTexture(GL_TEXTURE_CUBE_MAP, texture.id_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (GLenum face = 0; face < 6; ++face) {
        Image rgba = toRGBA(faces[face]);
        rgba.isFloat = false;  // RGBA8 faces
        std::vector<unsigned char> pixels = bytesOf(rgba);
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GL_RGBA8, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     pixels.data());
    }
    if (usesMipmaps(sampler.minFilter)) {
        texture.levels_ = 1 + int(std::floor(std::log2(size)));
        glGenerateMipmap(GL_TEXTURE_CUBE_MAP);
    }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, texture.levels_ - 1);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GLint(sampler.minFilter));
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GLint(sampler.magFilter));
    // GL 3.3's default, said out loud: each face filtered on its own, as the
    // hung pictures are, whatever a driver or an earlier caller chose.
    if (!kWebGl) {  // WebGL's are always seamless, and have no switch
        if (webGlRules())
            glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
        else
            glDisable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    }
    for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
        glTexParameteri(GL_TEXTURE_CUBE_MAP, wrap, GLint(sampler.wrapS));
    TEXMAP_GL_CHECK();
    return texture;
}

SamplerObject::SamplerObject(const Sampler& s) {
    glGenSamplers(1, &id_);
    glSamplerParameteri(id_, GL_TEXTURE_MIN_FILTER, GLint(s.minFilter));
    glSamplerParameteri(id_, GL_TEXTURE_MAG_FILTER, GLint(s.magFilter));
    glSamplerParameteri(id_, GL_TEXTURE_WRAP_S, GLint(s.wrapS));
    glSamplerParameteri(id_, GL_TEXTURE_WRAP_T, GLint(s.wrapT));
    if (!webGlRules()) {  // neither is in WebGL 2 (gl.h)
        glSamplerParameterfv(id_, GL_TEXTURE_BORDER_COLOR, &s.border[0]);
        glSamplerParameterf(id_, GL_TEXTURE_LOD_BIAS, s.lodBias);
    }
    TEXMAP_GL_CHECK();
}

SamplerObject::~SamplerObject() {
    if (id_) glDeleteSamplers(1, &id_);
}

float maxAnisotropy() {
    if (!GLAD_GL_ARB_texture_filter_anisotropic && !GLAD_GL_EXT_texture_filter_anisotropic) return 1.0f;
    float most = 1.0f;
    glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &most);
    return most;
}

void applySampler(Texture& texture, const Sampler& s) {
    bindTexture2D(texture.id());
    if (usesMipmaps(s.minFilter) && texture.levels_ == 1) {
        texture.levels_ = 1 + int(std::floor(std::log2(std::max(texture.width_, texture.height_))));
        setMaxLevel(texture.levels_ - 1);  // what it generates
        generateMipmaps();
    }
    setFilters(s.minFilter, s.magFilter);
    setWraps(s.wrapS, s.wrapT, s.border);
    setLodBias(s.lodBias);
    const float most = maxAnisotropy();
    if (most > 1.0f) setAnisotropy(std::clamp(s.anisotropy, 1.0f, most));
    TEXMAP_GL_CHECK();
}

}  // namespace texmap
