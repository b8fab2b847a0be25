#include "framework/scene_panel.h"

#include <imgui.h>

#include <glm/gtc/matrix_transform.hpp>
#include <string>

#include "framework/mesh.h"

namespace texmap {

void turnPicture(const PictureDesc& asLoaded, float yaw, float roll, PictureDesc& picture) {
    const glm::vec3 normal = glm::normalize(glm::cross(asLoaded.axisX, asLoaded.axisY));
    glm::mat4 turn = glm::rotate(glm::mat4(1), glm::radians(yaw), glm::vec3(0, 1, 0)) *
                     glm::rotate(glm::mat4(1), glm::radians(roll), normal);
    picture.axisX = glm::normalize(glm::vec3(turn * glm::vec4(asLoaded.axisX, 0)));
    picture.axisY = glm::normalize(glm::vec3(turn * glm::vec4(asLoaded.axisY, 0)));
}

void ScenePanel::reset(const Scene& scene) {
    loaded_ = scene.pictures;
    yaw_.clear(), roll_.clear();
}

bool ScenePanel::draw(Scene& scene) {
    for (size_t k = 0; k < scene.pictures.size() && k < loaded_.size(); ++k) {
        PictureDesc& p = scene.pictures[k];
        std::string label = "hung picture " + std::to_string(k + 1) + ": " + p.name + " (" + p.texture + ")";
        if (!ImGui::TreeNode(label.c_str())) continue;
        ImGui::DragFloat3("upper-left corner", &p.origin.x, 0.05f);
        bool turned = ImGui::SliderFloat("turn about y", &yaw_[k], -180, 180, "%.0f deg");
        turned |= ImGui::SliderFloat("roll", &roll_[k], -180, 180, "%.0f deg");
        if (turned) turnPicture(loaded_[k], yaw_[k], roll_[k], p);
        // Kept inside the range the scene format accepts.
        ImGui::DragFloat("width", &p.width, 0.05f, 1e-6f, 1e6f, "%.4g", ImGuiSliderFlags_AlwaysClamp);
        ImGui::DragFloat("height", &p.height, 0.05f, 1e-6f, 1e6f, "%.4g", ImGuiSliderFlags_AlwaysClamp);
        ImGui::TreePop();
    }
    if (scene.light && ImGui::TreeNode("light")) {
        ImGui::DragFloat3("position", &scene.light->position.x, 0.1f);
        ImGui::TreePop();
    }
    bool meshChanged = false;
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        ObjectDesc& o = scene.objects[i];
        std::string label = "mesh##" + std::to_string(i);
        if (!ImGui::BeginCombo(label.c_str(), o.mesh.c_str())) continue;
        for (const std::string& m : meshNames())
            if (ImGui::Selectable(m.c_str(), o.mesh == m) && o.mesh != m) o.mesh = m, meshChanged = true;
        ImGui::EndCombo();
    }
    if (meshChanged) {
        scene.depth = false;
        for (const ObjectDesc& o : scene.objects) scene.depth |= o.mesh != "square";
    }
    return meshChanged;
}

}  // namespace texmap
