// compare.h: how a rendered image is judged against its golden image.
//
// Each pixel's error is the largest channel difference, taken as the
// smallest over the pixel's 3x3 neighbourhood in the other image, both ways
// (yours against the golden and the golden against yours). The golden may be
// an interval per channel, an envelope, rather than one value. A rasteriser
// that moves a triangle edge by one pixel therefore costs nothing, while a
// wrong colour anywhere, or a shift of more than a pixel, still counts.
// Then, as idiff does: a pixel fails above `fail`; the image fails when more
// than `failPercent` % of pixels fail or any pixel exceeds `hardFail`.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "framework/image.h"

namespace texmap {

struct ImageComparison {
    bool sizeMismatch = false;
    double meanError = 0, maxError = 0, psnr = 0;  // plain per-pixel, for reports
    double maxNeighbourhoodError = 0;
    long failed = 0, pixels = 0;  // pixels over `fail` after the neighbourhood
    long nonFinite = 0;           // NaN or Inf pixels in yours
    int worstX = 0, worstY = 0;
    double failedPercent() const { return pixels ? 100.0 * double(failed) / double(pixels) : 100.0; }
};

ImageComparison compareImages(const Image& yours, const Image& golden, double fail);
// Against a golden envelope: each channel may lie anywhere in [low, high]
// (the solution rendered with lambda shifted both ways, graded.h).
ImageComparison compareImages(const Image& yours, const Image& low, const Image& high, double fail);
bool passes(const ImageComparison& c, double failPercent, double hardFail);
// "0.12% (allowed: 0.10%)", with enough digits that a failing share never
// prints equal to its limit.
std::string percentAgainstLimit(double share, double limit);

// Which known mistake's recorded image a failed picture matches best
// (worker.cpp): a candidate wins when `yours` passes against it as an image
// test would (compareImages, then passes) and its mean error is below the
// best so far, which starts at the golden's. The same verdicts as that
// comparison, but yours is converted once and each candidate is dropped at
// the first row that rules it out: most known mistakes differ everywhere.
// A candidate's block means (below), recorded when its image was made,
// rule it out without reading the image where they already show its mean
// error cannot beat the best.
struct ClampedPixels;
class MistakeMatcher {
  public:
    MistakeMatcher(const Image& yours, double fail, double failPercent, double hardFail, double meanToBeat);
    ~MistakeMatcher();
    bool mayBeCloser(const std::vector<double>& candidateBlockMeans) const;  // false: it cannot win
    bool closer(const Image& candidate);                                     // true: the new best
    double best() const { return best_; }

  private:
    std::unique_ptr<ClampedPixels> yours_;
    std::vector<double> blocks_;
    double fail_, failPercent_, hardFail_, best_;
};

// The mean of R, G and B over each cell of a 4x4 grid, clamped as compared:
// 48 numbers, row by row. Since a pixel's error is at least its difference
// in any one channel, the mean error between two images is at least the
// pixel-weighted sum, over the cells, of the largest channel difference of
// their cell means: a bound that needs neither image's pixels.
constexpr int kBlockGrid = 4;
std::vector<double> blockMeans(const Image& image);

// |yours - golden| * gain, clamped, RGB: the report's difference image.
Image differenceImage(const Image& yours, const Image& golden, float gain);

}  // namespace texmap
