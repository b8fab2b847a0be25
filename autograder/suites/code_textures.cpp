#include "autograder/suites/code_textures.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "framework/procedural.h"
#include "framework/scene.h"
#include "framework/texture.h"

namespace texmap::codes {

std::string wrapName(int mode) {
    std::string name = texmap::wrapName(GLenum(mode));  // the scene format's "mirrored_repeat"
    for (char& c : name) c = char(std::toupper(static_cast<unsigned char>(c)));
    return name;
}

int levelWidth(int size0, int level) {
    return std::max(1, size0 >> level);
}

int CodeTexture::lastLevel() const {
    return int(std::floor(std::log2(double(std::max(width, height)))));
}

// Sampler state under which no hardware read can pass for a texel read:
// trilinear a level and a half off, mirrored across s and a border colour
// no texel-code texel has across t. texelFetch ignores all of it.
Sampler hostileSampler() {
    Sampler s;
    s.minFilter = GL_LINEAR_MIPMAP_LINEAR, s.magFilter = GL_LINEAR;
    s.wrapS = GL_MIRRORED_REPEAT, s.wrapT = GL_CLAMP_TO_BORDER;
    s.border = glm::vec4(0.9f, 0.1f, 0.3f, 0.7f);
    s.lodBias = 1.5f;
    return s;
}

std::shared_ptr<void> bindCodeTextures(Program& probe) {
    struct Keep {
        Texture t[3];
        SamplerObject sampler{hostileSampler()};
        ~Keep() {
            for (GLuint unit = 0; unit < 3; ++unit) glBindSampler(unit, 0);
        }
    };
    auto keep = std::make_shared<Keep>();
    for (int k = 0; k < 3; ++k) {
        glActiveTexture(GLenum(GL_TEXTURE0 + k));
        keep->t[k] =
            createTexture(makeTexelCodeLevels(kTextures[k].width, kTextures[k].height), ImageRows::AsStored, Sampler{});
        glBindSampler(GLuint(k), keep->sampler.id());  // the same state on every unit: one compiled variant
        probe.setIfActive(kSamplers[k], k);
    }
    glActiveTexture(GL_TEXTURE0);
    return keep;
}

std::shared_ptr<void> bindLookupTexture(Program& probe) {
    // The same codes twice: repeated on unit 0, clamped to the edge on unit
    // 1, so that a lookup which wraps the coordinates itself shows.
    struct Both {
        Texture repeated, clamped;
    };
    auto both = std::make_shared<Both>();
    Sampler s;
    s.minFilter = s.magFilter = GL_NEAREST;
    Sampler edge = s;
    edge.wrapS = edge.wrapT = GL_CLAMP_TO_EDGE;
    glActiveTexture(GL_TEXTURE1);
    both->clamped = createTexture(makeTexelCodeLevels(8, 8)[0], ImageRows::AsStored, edge);
    glActiveTexture(GL_TEXTURE0);
    both->repeated = createTexture(makeTexelCodeLevels(8, 8)[0], ImageRows::AsStored, s);
    probe.setIfActive("code8x8", 0);
    probe.setIfActive("code8x8clamped", 1);
    return both;
}

std::string describeTexel(const Outputs& out) {
    glm::dvec4 v(out[0], out[1], out[2], out[3]);
    if (v == kBorder) return "the border colour";
    int level = int(std::lround(v.z * 16));
    if (v.w != 1.0 || level < 0 || level > 3) return showValue(GlslType::Vec4, out.data());
    // The code's own size at that level is unknown here; show the raw code too.
    return format("texel code (%.4g, %.4g) at level %d", v.x, v.y, level);
}

}  // namespace texmap::codes
