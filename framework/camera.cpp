#include "framework/camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace texmap {

glm::mat4 Camera::world2eye() const {
    return glm::lookAt(eye, target, up);
}

glm::mat4 Camera::eye2clip(float aspect) const {
    return glm::perspective(glm::radians(fovyDegrees), aspect, near, far);
}

OrbitControl::OrbitControl(const Camera& start) : base_(start) {
    glm::vec3 d = start.eye - start.target;
    distance_ = startDistance_ = std::max(glm::length(d), 1e-3f);
    yaw_ = std::atan2(d.x, d.z);
    pitch_ = std::asin(std::clamp(d.y / distance_, -1.0f, 1.0f));
}

void OrbitControl::drag(float dx, float dy) {
    yaw_ -= dx * 0.01f;
    // Stop short of the poles, where look-at's up vector degenerates.
    pitch_ = std::clamp(pitch_ + dy * 0.01f, -1.5f, 1.5f);
}

void OrbitControl::scroll(float steps) {
    distance_ = std::clamp(distance_ * std::pow(0.9f, steps), 0.01f * startDistance_, 100.0f * startDistance_);
}

Camera OrbitControl::camera() const {
    Camera c = base_;
    glm::vec3 d(std::cos(pitch_) * std::sin(yaw_), std::sin(pitch_), std::cos(pitch_) * std::cos(yaw_));
    c.eye = base_.target + distance_ * d;
    c.up = glm::vec3(0, 1, 0);
    return c;
}

}  // namespace texmap
