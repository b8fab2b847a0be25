// room.h: what the window draws over the scene and the graded image leaves
// out: the hung pictures where they hang (the room a mirror reflects), and
// the inspector's vectors and rays. Drawn with the scene's camera into the
// image shown, depth-tested against the scene's own depth buffer, so the
// object hides what is behind it.
#pragma once
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "framework/camera.h"
#include "framework/inspection.h"
#include "framework/program.h"
#include "framework/renderer.h"

namespace texmap {

class RoomOverlay {
  public:
    RoomOverlay();  // needs a current GL context
    ~RoomOverlay();
    RoomOverlay(const RoomOverlay&) = delete;
    RoomOverlay& operator=(const RoomOverlay&) = delete;

    // Into the bound framebuffer of `width` x `height`: each [[picture]] as a
    // quad from its corner o along w u_x and h u_y, showing its texture.
    void drawPictures(const Scene& scene, const SceneRenderer& renderer, const Camera& camera, int width, int height);
    // The inspector's segments as lines, over everything (no depth test).
    void drawSegments(const std::vector<InspectedSegment>& segments, const Camera& camera, int width, int height);

  private:
    void upload(const std::vector<float>& vertices);
    Program pictures_, lines_;
    GLuint vao_ = 0, vbo_ = 0;
};

// Where a world point lands in an image `width` x `height` seen by `camera`,
// in pixels from its top-left; false behind the eye.
bool projectToImage(glm::vec3 world, const Camera& camera, int width, int height, glm::vec2& at);

// A picture's labels: o and the tips of w u_x and h u_y, in world space.
struct PictureLabel {
    glm::vec3 at;
    std::string text;
};
std::vector<PictureLabel> pictureLabels(const Scene& scene);

}  // namespace texmap
