// camera.h: the eye. world2eye from look-at, eye2clip from a perspective, and
// an orbit control for the window (drag to turn, scroll to move in).
#pragma once
#include <glm/glm.hpp>

namespace texmap {

struct Camera {
    glm::vec3 eye{0, 0, 3}, target{0, 0, 0}, up{0, 1, 0};
    float fovyDegrees = 45.0f, near = 0.1f, far = 100.0f;

    glm::mat4 world2eye() const;
    glm::mat4 eye2clip(float aspect) const;
};

// Turns the camera about its target; keeps the distance between 1% and 100x
// of where it started, so scrolling can never put the eye on the target.
class OrbitControl {
  public:
    explicit OrbitControl(const Camera& start);
    void drag(float dxPixels, float dyPixels);
    void scroll(float steps);
    Camera camera() const;

  private:
    Camera base_;
    float yaw_ = 0, pitch_ = 0, distance_ = 1, startDistance_ = 1;
};

}  // namespace texmap
