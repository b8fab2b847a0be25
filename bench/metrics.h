// metrics.h: how far a method's picture is from the ground truth, over the
// pixels the truth measures (wholly on the plane), RGB in [0, 1].
#pragma once
#include <vector>

#include "bench/truth.h"
#include "framework/image.h"

namespace texmap::bench {

struct Errors {
    double rmse = 0, largest = 0;
    long nonFinite = 0;  // NaN or infinite values in the method's picture
};
Errors errors(const Picture& truth, const Image& method);

// Aliasing shown as flicker: as the plane moves by a fraction of a texel
// each frame, the RMS of the frame-to-frame change of the method's picture
// that the truth's own change does not explain, ((m1 - m0) - (g1 - g0)).
double flicker(const std::vector<Picture>& truths, const std::vector<Image>& methods);

// Contrast: the RMS deviation of grey (the mean of R, G and B) from its
// mean. For the sinusoid, the method's contrast against the truth's is the
// blur measure: under 1 blurs away detail the pixel should keep, over 1
// shows detail (aliases) it should have averaged out.
double contrast(const Picture& truth);
double contrast(const Picture& truth, const Image& method);  // the method's, on the truth's pixels

// Mean SSIM (Wang, Bovik, Sheikh and Simoncelli 2004) of grey, over 8 x 8
// windows every 4 pixels that lie wholly on measured pixels, with the
// paper's constants for values in [0, 1]; 1 where the two agree.
double ssim(const Picture& truth, const Image& method);

}  // namespace texmap::bench
