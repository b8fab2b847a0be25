#include "autograder/reference/sampling.h"

#include <algorithm>
#include <cmath>

namespace texmap::sampling {

long floorMod(long i, long n) {
    long m = i % n;
    return m < 0 ? m + n : m;
}

long wrapIndex(long i, long size, int mode) {
    switch (mode) {
        case codes::kRepeat:
            return floorMod(i, size);
        case codes::kMirroredRepeat: {
            long m = floorMod(i, 2 * size) - size;
            return (size - 1) - (m >= 0 ? m : -(1 + m));
        }
        case codes::kClampToBorder:
            return i < 0 || i >= size ? -1 : i;
        default:
            return std::clamp(i, 0L, size - 1);
    }
}

glm::dvec4 texelCode(long i, long j, int level, int w, int h) {
    int wl = levelWidth(w, level), hl = levelWidth(h, level);
    return {(double(i) + 0.5) / wl, (double(j) + 0.5) / hl, level / 16.0, 1.0};
}

static glm::dvec4 fetch(const CodeTexture& t, long i, long j, int level, glm::ivec2 wrap) {
    int wl = levelWidth(t.width, level), hl = levelWidth(t.height, level);
    long wi = wrapIndex(i, wl, wrap.x), wj = wrapIndex(j, hl, wrap.y);
    if (wi < 0 || wj < 0) return t.border;
    return texelCode(wi, wj, level, t.width, t.height);
}

glm::dvec4 nearest(const CodeTexture& t, glm::dvec2 uv, int level, glm::ivec2 wrap) {
    double u = uv.x * levelWidth(t.width, level), v = uv.y * levelWidth(t.height, level);
    return fetch(t, long(std::floor(u)), long(std::floor(v)), level, wrap);
}

glm::dvec4 bilinear(const CodeTexture& t, glm::dvec2 uv, int level, glm::ivec2 wrap) {
    double a = uv.x * levelWidth(t.width, level) - 0.5, b = uv.y * levelWidth(t.height, level) - 0.5;
    long i0 = long(std::floor(a)), j0 = long(std::floor(b));
    double alpha = a - std::floor(a), beta = b - std::floor(b);
    return (1 - alpha) * (1 - beta) * fetch(t, i0, j0, level, wrap) +
           alpha * (1 - beta) * fetch(t, i0 + 1, j0, level, wrap) +
           (1 - alpha) * beta * fetch(t, i0, j0 + 1, level, wrap) +
           alpha * beta * fetch(t, i0 + 1, j0 + 1, level, wrap);
}

double levelOfDetail(glm::dvec2 dx, glm::dvec2 dy, glm::ivec2 size, double bias) {
    glm::dvec2 s(size);
    double rho = std::max(glm::length(dx * s), glm::length(dy * s));
    if (!(rho > 0)) return -1000.0;
    return std::log2(rho) + bias;
}

glm::dvec4 trilinear(const CodeTexture& t, glm::dvec2 uv, double lambda, int lastLevel, glm::ivec2 wrap) {
    double d = std::clamp(lambda, 0.0, double(lastLevel));
    int lower = int(std::floor(d)), upper = std::min(lower + 1, lastLevel);
    return glm::mix(bilinear(t, uv, lower, wrap), bilinear(t, uv, upper, wrap), d - lower);
}

}  // namespace texmap::sampling
