#include "bench/metrics.h"

#include <algorithm>
#include <cmath>

namespace texmap::bench {

static glm::dvec3 rgbOf(const Image& image, int c, int r) {
    float p[3];
    image.get(c, r, p, 3);
    return {p[0], p[1], p[2]};
}

static double grey(glm::dvec3 v) {
    return (v.x + v.y + v.z) / 3;
}

Errors errors(const Picture& truth, const Image& method) {
    Errors e;
    double sum = 0;
    long n = 0;
    for (int r = 0; r < truth.height; ++r)
        for (int c = 0; c < truth.width; ++c) {
            if (!truth.counts(c, r)) continue;
            glm::dvec3 m = rgbOf(method, c, r);
            for (int k = 0; k < 3; ++k) {
                if (!std::isfinite(m[k])) {
                    e.nonFinite++;
                    continue;
                }
                double d = std::abs(m[k] - truth.at(c, r)[k]);
                sum += d * d, ++n;
                e.largest = std::max(e.largest, d);
            }
        }
    e.rmse = n ? std::sqrt(sum / double(n)) : 0;
    return e;
}

double flicker(const std::vector<Picture>& truths, const std::vector<Image>& methods) {
    double sum = 0;
    long n = 0;
    for (size_t f = 1; f < truths.size() && f < methods.size(); ++f)
        for (int r = 0; r < truths[f].height; ++r)
            for (int c = 0; c < truths[f].width; ++c) {
                if (!truths[f].counts(c, r) || !truths[f - 1].counts(c, r)) continue;
                glm::dvec3 d = (rgbOf(methods[f], c, r) - rgbOf(methods[f - 1], c, r)) -
                               (truths[f].at(c, r) - truths[f - 1].at(c, r));
                sum += glm::dot(d, d), n += 3;
            }
    return n ? std::sqrt(sum / double(n)) : 0;
}

template <class Grey>
static double contrastOf(const Picture& truth, Grey value) {
    double sum = 0, sum2 = 0;
    long n = 0;
    for (int r = 0; r < truth.height; ++r)
        for (int c = 0; c < truth.width; ++c)
            if (truth.counts(c, r)) {
                double g = value(c, r);
                sum += g, sum2 += g * g, ++n;
            }
    if (!n) return 0;
    double mean = sum / double(n);
    return std::sqrt(std::max(0.0, sum2 / double(n) - mean * mean));
}

double contrast(const Picture& truth) {
    return contrastOf(truth, [&](int c, int r) { return grey(truth.at(c, r)); });
}

double contrast(const Picture& truth, const Image& method) {
    return contrastOf(truth, [&](int c, int r) { return grey(rgbOf(method, c, r)); });
}

double ssim(const Picture& truth, const Image& method) {
    const double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
    double total = 0;
    long windows = 0;
    for (int r0 = 0; r0 + 8 <= truth.height; r0 += 4)
        for (int c0 = 0; c0 + 8 <= truth.width; c0 += 4) {
            double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
            bool whole = true;
            for (int r = r0; r < r0 + 8 && whole; ++r)
                for (int c = c0; c < c0 + 8; ++c) {
                    if (!truth.counts(c, r)) {
                        whole = false;
                        break;
                    }
                    double x = grey(truth.at(c, r)), y = grey(rgbOf(method, c, r));
                    sx += x, sy += y, sxx += x * x, syy += y * y, sxy += x * y;
                }
            if (!whole) continue;
            const double n = 64;
            double mx = sx / n, my = sy / n;
            double vx = sxx / n - mx * mx, vy = syy / n - my * my, cov = sxy / n - mx * my;
            total += (2 * mx * my + c1) * (2 * cov + c2) / ((mx * mx + my * my + c1) * (vx + vy + c2));
            ++windows;
        }
    return windows ? total / double(windows) : 1;
}

}  // namespace texmap::bench
