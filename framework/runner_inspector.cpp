#include "framework/runner_inspector.h"

#include <imgui.h>

#include <cstdio>

#include "framework/error.h"
#include "framework/room.h"

namespace texmap {

void WindowInspector::ask(const InspectRequest& q, const std::string& key) {
    if (!ask_) return;
    try {
        found_ = ask_(q);
    } catch (const Error& e) {
        found_ = Inspection{};
        found_.x = q.x, found_.y = q.y, found_.error = e.what();
    }
    key_ = key;
    std::printf("%s", inspectionText(found_).c_str());
    std::fflush(stdout);  // a test, or a script, reads the table as it comes
}

bool pixelUnder(double x, double y, int width, int height, int w, int h, const Scene& scene, int& px, int& py) {
    double u = (x - (width - w) / 2) / w, v = (y - (height - h) / 2) / h;
    if (u < 0 || v < 0 || u >= 1 || v >= 1) return false;
    px = int(u * scene.width), py = int(v * scene.height);
    return true;
}

void drawOverlayLabels(const Scene& scene, const Camera& camera, bool room, const Inspection& found, int w, int h,
                       float left, float top) {
    auto label = [&](glm::vec3 at, const std::string& text, ImU32 color) {
        glm::vec2 p;
        if (!projectToImage(at, camera, w, h, p)) return;
        ImGui::GetBackgroundDrawList()->AddText(ImVec2(left + p.x + 3, top + p.y - 14), color, text.c_str());
    };
    if (room)
        for (const PictureLabel& l : pictureLabels(scene)) label(l.at, l.text, IM_COL32(255, 255, 255, 230));
    for (const InspectedSegment& s : found.segments)
        if (!s.label.empty())
            label(s.to, s.label, IM_COL32(int(s.color.r * 255), int(s.color.g * 255), int(s.color.b * 255), 255));
}

}  // namespace texmap
