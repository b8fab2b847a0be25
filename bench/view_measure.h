// view_measure.h: the lab 1 window's error readout: what is on screen
// against the ground truth (truth.h), for the view, the filter and the step
// shown. `texmap bench`'s layer registers it (setViewMeasure).
#pragma once
#include <string>

#include "framework/view_readout.h"

namespace texmap::bench {

// One line for the panel: the RMSE and largest error of the picture in
// 8-bit steps, or why this view is not measured (a step that shows two
// pictures, a wrap other than GL_REPEAT, tex2 multiplied in, ...).
std::string measureLab1View(const ViewShown& shown);

}  // namespace texmap::bench
