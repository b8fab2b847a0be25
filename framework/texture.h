// texture.h: 2D textures. A Texture owns one GL texture name and nothing
// else; uploading and sampler state are plain functions whose GL calls are
// the ones the lecture shows (glTexImage2D, glTexParameteri, glGenerateMipmap).
// Procedural test images live in procedural.h.
#pragma once
#include <glm/vec4.hpp>
#include <vector>

#include "framework/gl.h"
#include "framework/image.h"

namespace texmap {

// Image files store row 0 at the top; glTexImage2D puts the first row it is
// given at t = 0. Which one you want depends on your texture coordinates, so
// the choice is always spelled out.
enum class ImageRows {
    AsStored,  // image row 0 at t = 0: upright with the lecture's table (top edge t = 0)
    FlipToGL,  // image row 0 at t = 1: upright when t grows upwards
};

struct Sampler {
    GLenum minFilter = GL_LINEAR_MIPMAP_LINEAR;
    GLenum magFilter = GL_LINEAR;
    GLenum wrapS = GL_REPEAT;
    GLenum wrapT = GL_REPEAT;
    glm::vec4 border{0, 0, 0, 0};  // used by GL_CLAMP_TO_BORDER only
    float anisotropy = 1.0f;       // 1 is off; clamped to what the driver offers
    float lodBias = 0.0f;
};

// True for the four *_MIPMAP_* min filters.
bool usesMipmaps(GLenum minFilter);

class Texture {
  public:
    Texture() = default;
    Texture(int width, int height);  // a new texture name, bound to GL_TEXTURE_2D on the active unit
    ~Texture();
    Texture(Texture&& other) noexcept;
    Texture& operator=(Texture&& other) noexcept;
    Texture(const Texture&) = delete;
    Texture& operator=(const Texture&) = delete;

    GLuint id() const { return id_; }
    int width() const { return width_; }
    int height() const { return height_; }
    int levels() const { return levels_; }
    bool isFloat() const { return isFloat_; }
    GLenum target() const { return target_; }  // GL_TEXTURE_2D, or GL_TEXTURE_CUBE_MAP

  private:
    friend Texture createTexture(const std::vector<Image>&, ImageRows, const Sampler&);
    friend Texture createCubeMap(const std::vector<Image>&, const Sampler&);
    friend void applySampler(Texture&, const Sampler&);
    GLuint id_ = 0;
    int width_ = 0, height_ = 0, levels_ = 0;
    bool isFloat_ = false;
    GLenum target_ = GL_TEXTURE_2D;
};

// Uploads `image` as level 0 (RGBA8, or RGBA32F for half and float images),
// then applies `sampler`. Leaves the texture bound to GL_TEXTURE_2D on the
// active unit.
Texture createTexture(const Image& image, ImageRows rows, const Sampler& sampler);
// Same, with the whole mip chain given (levels[0] is the full size, each next
// one half as large, rounded down, to 1x1): for test textures whose levels
// must differ from what glGenerateMipmap would average.
Texture createTexture(const std::vector<Image>& levels, ImageRows rows, const Sampler& sampler);
// A cube map from six square images of one size, in GL's face order +X, -X,
// +Y, -Y, +Z, -Z, each image's row 0 at t = 0 of its face (the spec's
// table of which direction reads which face at which s and t is in
// docs/labs/03-mirror.md). Filters and wraps from `sampler` (all three wraps
// the same as wrap_s); a mipmapped min filter builds the chain. Leaves it
// bound to GL_TEXTURE_CUBE_MAP on the active unit.
Texture createCubeMap(const std::vector<Image>& faces, const Sampler& sampler);
// glTexParameter for every field of `sampler`; builds the mip chain the
// first time a mipmapped min filter asks for it (without it the texture is
// incomplete and samples black). Leaves the texture bound.
void applySampler(Texture& texture, const Sampler& sampler);
// A GL sampler object (glGenSamplers) holding the state of `s`. Bound to a
// unit with glBindSampler, it overrides the state of whatever texture is on
// that unit; glBindSampler(unit, 0) gives the texture's own back.
class SamplerObject {
  public:
    explicit SamplerObject(const Sampler& s);
    ~SamplerObject();
    SamplerObject(const SamplerObject&) = delete;
    SamplerObject& operator=(const SamplerObject&) = delete;
    GLuint id() const { return id_; }

  private:
    GLuint id_ = 0;
};

// Largest anisotropy the current context offers; 1 without the extension.
float maxAnisotropy();

}  // namespace texmap
