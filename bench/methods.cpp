#include "bench/methods.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "framework/scene.h"
#include "framework/stats.h"

namespace texmap::bench {

const char* pathName(Path path) {
    return path == Path::Hardware ? "hardware" : "shader";
}

std::vector<Method> filterMethods(bool anisotropy) {
    const GLenum filters[] = {GL_NEAREST,
                              GL_LINEAR,
                              GL_NEAREST_MIPMAP_NEAREST,
                              GL_LINEAR_MIPMAP_NEAREST,
                              GL_NEAREST_MIPMAP_LINEAR,
                              GL_LINEAR_MIPMAP_LINEAR};
    std::vector<Method> out;
    for (Path path : {Path::Hardware, Path::Shader}) {
        for (GLenum f : filters) {
            Method m;
            m.path = path;
            m.sampler.minFilter = f;
            // Magnification follows the min filter's own kind of reading.
            m.sampler.magFilter = f == GL_NEAREST || f == GL_NEAREST_MIPMAP_NEAREST || f == GL_NEAREST_MIPMAP_LINEAR
                                      ? GL_NEAREST
                                      : GL_LINEAR;
            m.name = filterName(f);
            for (char& ch : m.name) ch = char(std::toupper(static_cast<unsigned char>(ch)));
            out.push_back(m);
        }
        if (path == Path::Hardware && anisotropy)
            for (int a : {2, 4, 8, 16}) {
                Method m;
                m.name = "aniso " + std::to_string(a) + "x";
                m.sampler.anisotropy = float(a);
                out.push_back(m);
            }
        for (int k : {2, 4}) {
            Method m;
            m.path = path;
            m.supersample = k;
            m.name = "trilinear " + std::to_string(k) + "x" + std::to_string(k);
            out.push_back(m);
        }
    }
    return out;
}

// Texels one lookup reads at level of detail `lambda`, q the last level.
static int fetchesAt(const Sampler& s, double lambda, int q) {
    bool mipNearestMin = s.minFilter == GL_NEAREST_MIPMAP_NEAREST || s.minFilter == GL_NEAREST_MIPMAP_LINEAR;
    double c = s.magFilter == GL_LINEAR && mipNearestMin ? 0.5 : 0.0;
    GLenum f = lambda <= c ? s.magFilter : s.minFilter;
    switch (f) {
        case GL_NEAREST:
        case GL_NEAREST_MIPMAP_NEAREST:
            return 1;
        case GL_LINEAR:
        case GL_LINEAR_MIPMAP_NEAREST:
            return 4;
        case GL_NEAREST_MIPMAP_LINEAR:
            return lambda >= q ? 1 : 2;  // the last level alone past it
        default:
            return lambda >= q ? 4 : 8;
    }
}

double fetchesPerPixel(const Method& m, const PlaneView& view, int texW, int texH) {
    const int q = int(std::floor(std::log2(std::max(texW, texH))));
    const int k = m.supersample;
    double sum = 0;
    long pixels = 0;
    for (int r = 0; r < view.height(); ++r)
        for (int c = 0; c < view.width(); ++c) {
            if (!view.covers(c, r)) continue;
            ++pixels;
            for (int j = 0; j < k; ++j)
                for (int i = 0; i < k; ++i) {
                    glm::dvec2 dx, dy;
                    view.derivatives(c + (i + 0.5) / k, view.height() - 1 - r + (j + 0.5) / k, dx, dy);
                    double px = glm::length(dx) / k, py = glm::length(dy) / k;
                    double most = std::max(px, py), least = std::max(std::min(px, py), 1e-12);
                    if (m.sampler.anisotropy > 1) {
                        // (A ratio of 8 computed as 8.0000001 is 8 probes, not 9.)
                        double n = std::min(std::ceil(most / least - 1e-6), double(m.sampler.anisotropy));
                        sum += n * fetchesAt(m.sampler, std::log2(most / n) + m.sampler.lodBias, q);
                    } else {
                        sum += fetchesAt(m.sampler, std::log2(most) + m.sampler.lodBias, q);
                    }
                }
        }
    return pixels ? sum / double(pixels) : 0;
}

// The resolve pass of supersampling: each pixel the mean of its k x k
// samples, read with texelFetch from the big target.
static const char* kResolveVertex =
    "void main() {\n"
    "    vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);\n"
    "    gl_Position = vec4(p, 0.0, 1.0);  // one triangle over the whole target\n"
    "}\n";
static const char* kResolveFragment =
    "uniform sampler2D samples;\n"
    "uniform int k;\n"
    "out vec4 color;\n"
    "void main() {\n"
    "    ivec2 first = ivec2(gl_FragCoord.xy) * k;\n"
    "    vec4 sum = vec4(0.0);\n"
    "    for (int j = 0; j < k; ++j)\n"
    "        for (int i = 0; i < k; ++i) sum += texelFetch(samples, first + ivec2(i, j), 0);\n"
    "    color = sum / float(k * k);\n"
    "}\n";

MethodRunner::MethodRunner(Scene& scene, const Lab& lab, ProgramCache& programs)
    : scene_(scene),
      programs_(programs),
      renderer_(scene, lab),
      target_(scene.width, scene.height, ColorFormat::RGBA32F, scene.depth) {
    resolve_ =
        compileProgram({{"bench resolve (vertex)", kResolveVertex}}, {{"bench resolve (fragment)", kResolveFragment}});
    glGenVertexArrays(1, &vao_);
}

MethodRunner::~MethodRunner() {
    glDeleteVertexArrays(1, &vao_);
}

void MethodRunner::frame(const Method& m) {
    const int step = m.path == Path::Hardware ? 1 : 5;
    Sampler s = m.sampler;
    s.wrapS = s.wrapT = GL_REPEAT;
    if (!(renderer_.sampler("tex1").minFilter == s.minFilter && renderer_.sampler("tex1").magFilter == s.magFilter &&
          renderer_.sampler("tex1").anisotropy == s.anisotropy))
        renderer_.setSampler("tex1", s);
    const int k = m.supersample;
    if (k == 1) {
        target_.bind();
        renderer_.draw(programs_, step, scene_.camera, scene_.width, scene_.height);
        return;
    }
    if (!big_ || big_->width() != k * scene_.width)
        big_ = std::make_unique<Framebuffer>(k * scene_.width, k * scene_.height, ColorFormat::RGBA32F, scene_.depth);
    big_->bind();
    renderer_.draw(programs_, step, scene_.camera, k * scene_.width, k * scene_.height);
    target_.bind();
    resolve_.use();
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, big_->colorTexture());
    resolve_.set("samples", 0);
    resolve_.set("k", k);
    glDisable(GL_DEPTH_TEST);
    glBindVertexArray(vao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
}

Image MethodRunner::render(const Method& m) {
    frame(m);
    return target_.read();
}

FrameTimes MethodRunner::time(const Method& m, int warmup, int frames, double budget) {
    return timeFrames([&] { frame(m); }, warmup, frames, budget);
}

FrameTimes timeFrames(const std::function<void()>& frame, int warmup, int frames, double budget) {
    using Clock = std::chrono::steady_clock;
    GLuint query = 0;
    glGenQueries(1, &query);
    std::vector<double> wall, gpu;
    auto begin = Clock::now();
    for (int i = 0; i < warmup + frames; ++i) {
        if (wall.size() >= 5 && std::chrono::duration<double>(Clock::now() - begin).count() > budget) break;
        auto t0 = Clock::now();
        glBeginQuery(GL_TIME_ELAPSED, query);
        frame();
        glEndQuery(GL_TIME_ELAPSED);
        glFinish();
        double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        GLuint64 ns = 0;
        glGetQueryObjectui64v(query, GL_QUERY_RESULT, &ns);
        if (i >= warmup) wall.push_back(ms), gpu.push_back(double(ns) / 1e6);
    }
    glDeleteQueries(1, &query);
    return {median(wall), median(gpu)};
}

}  // namespace texmap::bench
