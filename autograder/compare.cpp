#include "autograder/compare.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "framework/format.h"

namespace texmap {

// Pixels as float RGBA rows, top first, each finite value clamped to [0, 1]
// as the display and the 8-bit goldens clamp it (a highlight over 1 is white,
// not an error); NaN and infinity kept, to be counted.
struct ClampedPixels {
    int w = 0, h = 0;
    std::vector<float> v;
    explicit ClampedPixels(const Image& image) : w(image.width), h(image.height), v(toRGBA(image).pixels) {
        for (float& x : v)
            if (std::isfinite(x)) x = std::clamp(x, 0.0f, 1.0f);
    }
    const float* at(int x, int y) const { return &v[(size_t(y) * size_t(w) + size_t(x)) * 4]; }
};

namespace {

// Largest channel distance from a to the interval [low, high]; NaN against
// anything counts as the worst error.
double pixelError(const float* a, const float* low, const float* high) {
    double e = 0;
    for (int c = 0; c < 4; ++c) {
        double v = a[c], lo = std::min(low[c], high[c]), hi = std::max(low[c], high[c]);
        double d = std::max({0.0, lo - v, v - hi});
        if (!std::isfinite(d) || std::isnan(v) || std::isnan(lo) || std::isnan(hi)) return 1e9;
        e = std::max(e, d);
    }
    return e;
}

// The best match within one pixel: yours at (x, y) against the golden
// interval at each neighbour, or (fromGolden) the golden interval at (x, y)
// against each neighbour of yours.
double bestNear(const ClampedPixels& yours, const ClampedPixels& low, const ClampedPixels& high, int x, int y,
                bool fromGolden) {
    double best = 1e9;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            int nx = x + dx, ny = y + dy;
            if (nx < 0 || ny < 0 || nx >= low.w || ny >= low.h) continue;
            int yx = fromGolden ? nx : x, yy = fromGolden ? ny : y, gx = fromGolden ? x : nx, gy = fromGolden ? y : ny;
            best = std::min(best, pixelError(yours.at(yx, yy), low.at(gx, gy), high.at(gx, gy)));
        }
    return best;
}

}  // namespace

ImageComparison compareImages(const Image& yours, const Image& golden, double fail) {
    return compareImages(yours, golden, golden, fail);
}

ImageComparison compareImages(const Image& yours, const Image& low, const Image& high, double fail) {
    ImageComparison c;
    ClampedPixels a(yours), b(low);
    std::unique_ptr<ClampedPixels> own =
        &high == &low ? nullptr : std::make_unique<ClampedPixels>(high);  // one golden: once
    const ClampedPixels& h = own ? *own : b;
    if (a.w != b.w || a.h != b.h || h.w != b.w || h.h != b.h) {
        c.sizeMismatch = true;
        c.failed = c.pixels = 1;
        c.maxError = c.maxNeighbourhoodError = 1;
        return c;
    }
    c.pixels = long(a.w) * a.h;
    double sum = 0, sumSquares = 0;
    for (int y = 0; y < a.h; ++y)
        for (int x = 0; x < a.w; ++x) {
            double plain = pixelError(a.at(x, y), b.at(x, y), h.at(x, y));
            if (plain >= 1e9) c.nonFinite++, plain = 1;
            sum += plain, sumSquares += plain * plain;
            c.maxError = std::max(c.maxError, plain);
            double e = plain <= fail ? plain : std::max(bestNear(a, b, h, x, y, false), bestNear(a, b, h, x, y, true));
            if (e > c.maxNeighbourhoodError) c.maxNeighbourhoodError = e, c.worstX = x, c.worstY = y;
            if (e > fail) c.failed++;
        }
    c.meanError = sum / double(c.pixels);
    double rms = std::sqrt(sumSquares / double(c.pixels));
    c.psnr = rms > 0 ? 20 * std::log10(1.0 / rms) : 99;
    return c;
}

namespace {

// Where cell i of the grid starts along a side of `size` pixels (cell i ends where i + 1 starts).
int cellStart(int i, int size) {
    return i * size / kBlockGrid;
}

std::vector<double> blockMeansOf(const ClampedPixels& p) {
    std::vector<double> means;
    for (int j = 0; j < kBlockGrid; ++j)
        for (int i = 0; i < kBlockGrid; ++i) {
            double sum[3] = {0, 0, 0};
            int x0 = cellStart(i, p.w), x1 = cellStart(i + 1, p.w), y0 = cellStart(j, p.h), y1 = cellStart(j + 1, p.h);
            for (int y = y0; y < y1; ++y)
                for (int x = x0; x < x1; ++x)
                    for (int c = 0; c < 3; ++c) sum[c] += p.at(x, y)[c];
            double n = std::max(1.0, double(x1 - x0) * double(y1 - y0));
            for (double s : sum) means.push_back(s / n);
        }
    return means;
}

}  // namespace

std::vector<double> blockMeans(const Image& image) {
    return blockMeansOf(ClampedPixels(image));
}

MistakeMatcher::MistakeMatcher(const Image& yours, double fail, double failPercent, double hardFail, double meanToBeat)
    : yours_(std::make_unique<ClampedPixels>(yours)),
      blocks_(blockMeansOf(*yours_)),
      fail_(fail),
      failPercent_(failPercent),
      hardFail_(hardFail),
      best_(meanToBeat) {}

MistakeMatcher::~MistakeMatcher() = default;

bool MistakeMatcher::mayBeCloser(const std::vector<double>& candidate) const {
    const ClampedPixels& a = *yours_;
    if (candidate.size() != blocks_.size() || a.w < kBlockGrid || a.h < kBlockGrid) return true;
    // The recorded means carry 6 decimals: each may be off by 5e-7.
    const double rounding = 1e-6;
    double bound = 0;
    for (int j = 0; j < kBlockGrid; ++j)
        for (int i = 0; i < kBlockGrid; ++i) {
            size_t cell = size_t(j * kBlockGrid + i) * 3;
            double largest = 0;
            for (size_t c = 0; c < 3; ++c)
                largest = std::max(largest, std::fabs(blocks_[cell + c] - candidate[cell + c]) - rounding);
            bound += largest * double(cellStart(i + 1, a.w) - cellStart(i, a.w)) *
                     double(cellStart(j + 1, a.h) - cellStart(j, a.h));
        }
    // A NaN mean in yours drops out of std::max, so its cell bounds nothing;
    // closer() rules such a picture out anyway.
    return !(bound / (double(a.w) * a.h) >= best_);
}

// compareImages, passes and the mean against best_, row by row: every test
// below is one that the whole comparison could only confirm, since the
// failed count, the largest error and the sum of errors only grow.
bool MistakeMatcher::closer(const Image& candidate) {
    const ClampedPixels& a = *yours_;
    ClampedPixels b(candidate);
    if (a.w != b.w || a.h != b.h || a.w == 0 || a.h == 0) return false;  // as passes() says of them
    const double pixels = double(a.w) * a.h;
    double sum = 0;
    long failed = 0;
    for (int y = 0; y < a.h; ++y) {
        for (int x = 0; x < a.w; ++x) {
            double plain = pixelError(a.at(x, y), b.at(x, y), b.at(x, y));
            if (plain >= 1e9) return false;  // NaN or infinity: never passes
            sum += plain;
            double e = plain <= fail_ ? plain : std::max(bestNear(a, b, b, x, y, false), bestNear(a, b, b, x, y, true));
            if (e > hardFail_) return false;
            if (e > fail_ && 100.0 * double(++failed) / pixels > failPercent_) return false;
        }
        if (!(sum / pixels < best_)) return false;  // as the whole comparison's `meanError < best`
    }
    best_ = sum / pixels;
    return true;
}

std::string percentAgainstLimit(double share, double limit) {
    int digits = 2;
    while (digits < 8 && share > limit && format("%.*f", digits, share) == format("%.*f", digits, limit)) digits++;
    return format("%.*f%% (allowed: %.*f%%)", digits, share, digits, limit);
}

bool passes(const ImageComparison& c, double failPercent, double hardFail) {
    return !c.sizeMismatch && c.nonFinite == 0 && c.failedPercent() <= failPercent &&
           c.maxNeighbourhoodError <= hardFail;
}

Image differenceImage(const Image& yours, const Image& golden, float gain) {
    ClampedPixels a(yours), b(golden);
    Image d(std::min(a.w, b.w), std::min(a.h, b.h), 4, true);
    for (int y = 0; y < d.height; ++y)
        for (int x = 0; x < d.width; ++x) {
            float* q = d.at(x, y);
            for (int c = 0; c < 3; ++c) q[c] = std::clamp(std::fabs(a.at(x, y)[c] - b.at(x, y)[c]) * gain, 0.0f, 1.0f);
            q[3] = 1;
        }
    return d;
}

}  // namespace texmap
