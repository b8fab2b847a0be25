// view_readout.h: a line in the window's panel that measures the picture on
// screen against something the framework does not have. `texmap bench`'s
// layer adds one for lab 1: the error of what is shown against its ground
// truth (bench/view_measure.h). A student copy has no such layer, and the
// panel shows no such line.
#pragma once
#include <functional>
#include <future>
#include <map>
#include <string>

#include "framework/image.h"
#include "framework/scene.h"

namespace texmap {

// What is on screen: the scene with the camera, samplers and parameters as
// the window has them now, the step, and the picture at the scene's size.
struct ViewShown {
    Scene scene;
    int step = 1;
    std::map<std::string, float> params;
    Image picture;
};

// Runs on a worker thread and must not touch GL; returns the panel's line.
using ViewMeasure = std::function<std::string(const ViewShown&)>;
void setViewMeasure(const std::string& lab, ViewMeasure measure);

// The window's side: once what is shown has stayed the same for a moment,
// the lab's measure runs on a worker thread; the panel shows its last answer.
class ViewReadout {
  public:
    explicit ViewReadout(const std::string& lab);
    ~ViewReadout();  // waits for a measure still running
    bool active() const { return bool(measure_); }
    // Each turn of the window's loop. `key` differs whenever anything shown
    // changed; `capture` is called (on this thread, GL current) only when a
    // measure starts. True when a new answer came in: draw again.
    bool update(const std::string& key, const std::function<ViewShown()>& capture);
    // The last answer, and whether the view has changed since.
    std::string text() const;

  private:
    ViewMeasure measure_;
    std::string key_, measuredKey_, runningKey_, text_;
    double changedAt_ = 0;
    std::future<std::string> running_;
};

}  // namespace texmap
