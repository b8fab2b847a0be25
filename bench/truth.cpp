#include "bench/truth.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace texmap::bench {

static long floorMod(long i, long n) {
    long m = i % n;
    return m < 0 ? m + n : m;
}

glm::dvec3 bilinearRepeat(const Image& t, glm::dvec2 uv) {
    // Texel centres sit at i + 1/2: the weights come from uv - 1/2.
    double a = uv.x - 0.5, b = uv.y - 0.5;
    double fa = std::floor(a), fb = std::floor(b);
    double alpha = a - fa, beta = b - fb;
    long i0 = floorMod(long(fa), t.width), j0 = floorMod(long(fb), t.height);
    long i1 = (i0 + 1) % t.width, j1 = (j0 + 1) % t.height;
    auto texel = [&](long i, long j) {
        const float* p = t.at(int(i), int(j));
        return t.channels >= 3 ? glm::dvec3(p[0], p[1], p[2]) : glm::dvec3(p[0]);
    };
    return (1 - beta) * ((1 - alpha) * texel(i0, j0) + alpha * texel(i1, j0)) +
           beta * ((1 - alpha) * texel(i0, j1) + alpha * texel(i1, j1));
}

// One sample at the centre of each of the n x n cells: the midpoint rule,
// exact where the texture is linear across a cell (a jittered sample is
// not), its error falling as 1/n^2 where the reconstruction is smooth.
static glm::dvec3 pixelIntegral(const PlaneView& view, const Image& t, int c, int r, int nx, int ny) {
    double y0 = view.height() - 1 - r;
    glm::dvec3 sum(0);
    int taken = 0;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            glm::dvec2 uv;
            double x = c + (i + 0.5) / nx, y = y0 + (j + 0.5) / ny;
            if (view.texelAt(x, y, uv)) sum += bilinearRepeat(t, uv), ++taken;
        }
    return taken ? sum / double(taken) : glm::dvec3(0);
}

// Rows split between the cores; each row's work is independent.
template <class F>
static void forRows(int height, F&& row) {
    int threads = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
    std::vector<std::thread> pool;
    for (int k = 0; k < threads; ++k)
        pool.emplace_back([&, k] {
            for (int r = k; r < height; r += threads) row(r);
        });
    for (std::thread& t : pool) t.join();
}

static Picture emptyPicture(const PlaneView& view) {
    Picture p;
    p.width = view.width(), p.height = view.height();
    p.rgb.assign(size_t(p.width) * size_t(p.height), glm::dvec3(0));
    p.covered.assign(p.rgb.size(), 0);
    return p;
}

Picture boxIntegral(const PlaneView& view, const Image& texture, int n) {
    Picture p = emptyPicture(view);
    forRows(p.height, [&](int r) {
        for (int c = 0; c < p.width; ++c)
            if (view.covers(c, r)) {
                p.covered[size_t(r) * size_t(p.width) + size_t(c)] = 1;
                p.at(c, r) = pixelIntegral(view, texture, c, r, n, n);
            }
    });
    return p;
}

Truth groundTruth(const PlaneView& view, const Image& texture, const TruthOptions& o) {
    Truth truth;
    Picture coarse = emptyPicture(view), fine = emptyPicture(view);
    std::vector<unsigned char> refined(coarse.rgb.size(), 0), unsettled(coarse.rgb.size(), 0);
    forRows(view.height(), [&](int r) {
        for (int c = 0; c < view.width(); ++c) {
            if (!view.covers(c, r)) continue;
            glm::dvec2 k[4];
            view.corners(c, r, k);
            // Texels the pixel spans along window x (its bottom and top
            // edges) and along y (its sides): a grazing floor's pixel spans
            // a few across and hundreds down.
            double ex = std::max(glm::length(k[1] - k[0]), glm::length(k[3] - k[2]));
            double ey = std::max(glm::length(k[2] - k[0]), glm::length(k[3] - k[1]));
            int nx = std::clamp(int(std::ceil(ex * o.perTexel)), o.samples, o.most);
            int ny = std::clamp(int(std::ceil(ey * o.perTexel)), o.samples, o.most);
            size_t at = size_t(r) * size_t(view.width()) + size_t(c);
            coarse.covered[at] = fine.covered[at] = 1;
            coarse.rgb[at] = pixelIntegral(view, texture, c, r, nx, ny);
            fine.rgb[at] = pixelIntegral(view, texture, c, r, 2 * nx, 2 * ny);
            // A pixel spanning more texels than the cap samples (a grazing
            // floor's) can pass the picture's RMSE and still be off.
            auto apart = [&] {
                glm::dvec3 d = glm::abs(fine.rgb[at] - coarse.rgb[at]);
                return std::max({d.x, d.y, d.z}) > kTruthTolerance;
            };
            // Twice as many cells along the axes the pixel's span wants more
            // on (the capped one of a grazing pixel), else along both.
            bool wantsX = ex * o.perTexel > nx, wantsY = ey * o.perTexel > ny;
            if (!wantsX && !wantsY) wantsX = wantsY = true;
            bool again = apart();
            refined[at] = again;
            while (again && 2 * std::max(wantsX ? 2 * nx : nx, wantsY ? 2 * ny : ny) <= o.refineTo) {
                nx *= wantsX ? 2 : 1, ny *= wantsY ? 2 : 1;
                coarse.rgb[at] = fine.rgb[at];
                fine.rgb[at] = pixelIntegral(view, texture, c, r, 2 * nx, 2 * ny);
                again = apart();
            }
            unsettled[at] = again;
        }
    });
    for (size_t i = 0; i < refined.size(); ++i) truth.refined += refined[i], truth.unsettled += unsettled[i];
    double sum = 0;
    long count = 0;
    for (size_t i = 0; i < fine.rgb.size(); ++i)
        if (fine.covered[i]) {
            glm::dvec3 d = glm::abs(fine.rgb[i] - coarse.rgb[i]);
            sum += glm::dot(d, d), count += 3;
            truth.largest = std::max({truth.largest, d.x, d.y, d.z});
        }
    truth.convergence = count ? std::sqrt(sum / double(count)) : 0;
    truth.picture = std::move(fine);
    return truth;
}

}  // namespace texmap::bench
