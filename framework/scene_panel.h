// scene_panel.h: the window's controls for what a scene places: each hung
// picture's corner, turn and size, the light, and each object's mesh, so a
// lecturer can move the picture a mirror reflects and see it follow.
#pragma once
#include <map>

#include "framework/scene.h"

namespace texmap {

// A picture's axes turned from the scene's own: by `yaw` degrees about the
// world's y axis, after `roll` degrees about the picture's own normal
// (axis_x x axis_y). Both stay unit length and perpendicular.
void turnPicture(const PictureDesc& asLoaded, float yaw, float roll, PictureDesc& picture);

class ScenePanel {
  public:
    // For a newly loaded scene: its pictures' axes as loaded, no turn yet.
    void reset(const Scene& scene);
    // Draws the controls into the current ImGui window and changes `scene`
    // in place. True when a mesh changed: the caller must make the scene's
    // renderer (and its depth buffer) again.
    bool draw(Scene& scene);

  private:
    std::vector<PictureDesc> loaded_;
    std::map<size_t, float> yaw_, roll_;
};

}  // namespace texmap
