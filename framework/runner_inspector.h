// runner_inspector.h: the window's side of the inspector (inspection.h). It
// keeps the pixel last asked about and what was found there, knows when to
// ask again, and draws the room's and the rays' labels over the picture.
#pragma once
#include <string>

#include "framework/camera.h"
#include "framework/inspection.h"

namespace texmap {

class WindowInspector {
  public:
    WindowInspector() = default;
    explicit WindowInspector(Inspector ask) : ask_(std::move(ask)) {}
    bool available() const { return bool(ask_); }
    bool active() const { return found_.x >= 0; }
    const Inspection& found() const { return found_; }
    void clear() { found_ = Inspection{}, key_.clear(); }
    // What the inspector compiled goes with it: before the window's context does.
    void release() { ask_ = nullptr; }
    // Asks about the request's pixel and prints the answer; `key` is what
    // that answer depends on (stale() compares it).
    void ask(const InspectRequest& request, const std::string& key);
    bool stale(const std::string& key) const { return active() && key != key_; }

  private:
    Inspector ask_;
    Inspection found_;
    std::string key_;
};

// The scene pixel under window point (x, y), where the scene's image fills
// w x h in the middle of a window `width` x `height`; false off the image.
bool pixelUnder(double x, double y, int width, int height, int w, int h, const Scene& scene, int& px, int& py);

// In an ImGui frame: the hung pictures' labels (with `room`) and the rays'
// labels, where their points land in the picture of w x h at (left, top).
void drawOverlayLabels(const Scene& scene, const Camera& camera, bool room, const Inspection& found, int w, int h,
                       float left, float top);

}  // namespace texmap
