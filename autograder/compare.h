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
#include <string>

#include "image.h"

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

// |yours - golden| * gain, clamped, RGB: the report's difference image.
Image differenceImage(const Image& yours, const Image& golden, float gain);

}  // namespace texmap
