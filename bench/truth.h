// truth.h: the ground truth every filtering method is measured against,
// independent of all of them: for each pixel, the box integral over the
// pixel of the bilinearly reconstructed level-0 texture under the exact
// perspective mapping, in double precision on the CPU.
//
// The integral is estimated with Nx x Ny stratified samples (one sample at
// the centre of each cell of an Nx x Ny grid over the pixel), Nx and Ny
// chosen per pixel from the texels its edges span along window x and y,
// so that the cells stay under half a texel long where the pixel covers up
// to 128 texels. It is computed twice, with N and with 2N (in both
// directions); their difference is the
// truth's own error, and a truth is accepted only when it is under the
// tolerance the report states (kTruthTolerance).
#pragma once
#include <glm/glm.hpp>
#include <vector>

#include "bench/view.h"
#include "framework/image.h"

namespace texmap::bench {

// RMSE between the N and 2N estimates, RGB in [0, 1], at most half an 8-bit
// step; it is also the least difference between two methods' errors the
// report calls a difference (report.h): closer than this they tie.
constexpr double kTruthTolerance = 0.5 / 255;

struct TruthOptions {
    int samples = 8;        // the least N in each direction
    int most = 128;         // the largest N from the pixel's span (2N is twice this)
    double perTexel = 4.0;  // cells per texel the pixel spans in that direction
    // A pixel whose N and 2N estimates still differ by more than half an
    // 8-bit step in a channel is estimated again at twice N, until they
    // agree or 2N reaches this in each direction.
    int refineTo = 1024;
};

// A picture of values, with a mask of the pixels that count (wholly on the
// plane); row 0 at the top, as an Image.
struct Picture {
    int width = 0, height = 0;
    std::vector<glm::dvec3> rgb;
    std::vector<unsigned char> covered;
    glm::dvec3& at(int c, int r) { return rgb[size_t(r) * size_t(width) + size_t(c)]; }
    const glm::dvec3& at(int c, int r) const { return rgb[size_t(r) * size_t(width) + size_t(c)]; }
    bool counts(int c, int r) const { return covered[size_t(r) * size_t(width) + size_t(c)] != 0; }
};

struct Truth {
    Picture picture;         // the 2N estimate
    double convergence = 0;  // RMSE between the N and 2N estimates
    double largest = 0;      // their largest difference in one channel, after refining
    long refined = 0;        // pixels estimated again at a larger N
    long unsettled = 0;      // pixels still over half a step apart at refineTo
    bool accepted() const { return convergence <= kTruthTolerance; }
};

// The level-0 texture, as uploaded (an 8-bit texture's values k/255), read
// with GL_REPEAT in s and t: the scenes the bench draws all repeat.
// `texture` has row 0 at t = 0 (ImageRows::AsStored).
glm::dvec3 bilinearRepeat(const Image& texture, glm::dvec2 uv);

Truth groundTruth(const PlaneView& view, const Image& texture, const TruthOptions& options = {});

// The estimate with exactly n x n samples in every pixel (no adaptation):
// what the convergence test compares across n.
Picture boxIntegral(const PlaneView& view, const Image& texture, int n);

}  // namespace texmap::bench
