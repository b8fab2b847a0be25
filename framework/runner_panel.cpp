#include "framework/runner_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <optional>

#include "framework/panel_text.h"
#include "framework/texture.h"

namespace texmap {
namespace {

namespace fs = std::filesystem;

// A parameter's widget by what its value means: a switch is a checkbox, a
// count an integer slider, anything else a slider over its range.
void drawParam(const LabParam& p, float& value) {
    switch (p.kind) {
        case LabParam::Kind::Switch: {
            bool on = value >= 0.5f;
            if (ImGui::Checkbox(p.name.c_str(), &on)) value = on ? 1.0f : 0.0f;
            break;
        }
        case LabParam::Kind::Count: {
            int n = int(std::lround(value));
            if (ImGui::SliderInt(p.name.c_str(), &n, int(p.lo), int(p.hi))) value = float(n);
            break;
        }
        case LabParam::Kind::Real:
            ImGui::SliderFloat(p.name.c_str(), &value, p.lo, p.hi);
            break;
    }
    if (!p.help.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", p.help.c_str());
}

// A texture's filters, wraps, anisotropy and LOD bias; the new sampler, if
// the student changed one.
std::optional<Sampler> drawSamplerMenu(const std::string& name, const Sampler& current) {
    if (!ImGui::TreeNode(name.c_str())) return std::nullopt;
    Sampler s = current;
    auto combo = [](const char* label, GLenum& value, std::initializer_list<GLenum> choices, auto nameOf) {
        if (!ImGui::BeginCombo(label, nameOf(value))) return;
        for (GLenum c : choices)
            if (ImGui::Selectable(nameOf(c), c == value)) value = c;
        ImGui::EndCombo();
    };
    combo("min filter", s.minFilter,
          {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR,
           GL_LINEAR_MIPMAP_LINEAR},
          filterName);
    combo("mag filter", s.magFilter, {GL_NEAREST, GL_LINEAR}, filterName);
    std::initializer_list<GLenum> wraps = {GL_REPEAT, GL_MIRRORED_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER};
    combo("wrap s", s.wrapS, wraps, wrapName);
    combo("wrap t", s.wrapT, wraps, wrapName);
    ImGui::SliderFloat("anisotropy", &s.anisotropy, 1, std::max(1.0f, maxAnisotropy()));
    ImGui::SliderFloat("LOD bias", &s.lodBias, -4, 4);
    ImGui::TreePop();
    if (std::memcmp(&s, &current, sizeof s) == 0) return std::nullopt;
    return s;
}

}  // namespace

const char* Comparison::name() const {
    switch (with) {
        case With::Solution:
            return "solution";
        case With::Golden:
            return "golden image";
        case With::Nothing:
            break;
    }
    return "nothing (no solution or golden here)";
}

PanelRequests drawRunnerPanel(PanelView& v, int height) {
    PanelRequests asked;
    const float width = v.lecture ? 560.0f : 360.0f;
    ImGui::SetNextWindowPos(ImVec2(8, v.error.empty() ? 8.0f : float(height) * 0.35f), ImGuiCond_Always);
    ImGui::SetNextWindowSizeConstraints(ImVec2(width, 0), ImVec2(width, float(height) - 16));
    beginPanel(v.lab.id.c_str(), nullptr, ImGuiWindowFlags_AlwaysAutoResize, v.lecture);
    if (!v.error.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.35f, 0.35f, 1));
        ImGui::TextWrapped("%s", v.error.c_str());
        ImGui::PopStyleColor();
        ImGui::Separator();
    }
    ImGui::TextWrapped("%s", v.timing.c_str());
    const LabStep& step = v.lab.steps[size_t(v.step - 1)];
    ImGui::TextWrapped("Step %d/%d: %s", v.step, v.lab.lastStep(), step.title.c_str());
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("%s", step.note.c_str());
    ImGui::PopStyleColor();
    ImGui::SliderInt("step", &v.step, 1, v.lab.lastStep());
    if (ImGui::BeginCombo("scene", fs::path(v.scenes[v.sceneIndex]).stem().c_str())) {
        for (size_t i = 0; i < v.scenes.size(); ++i)
            if (ImGui::Selectable(fs::path(v.scenes[i]).stem().c_str(), i == v.sceneIndex) && i != v.sceneIndex)
                asked.scene = int(i);
        ImGui::EndCombo();
    }
    for (const LabParam& p : v.lab.params) drawParam(p, v.renderer.params()[p.name]);
    for (const TextureDesc& t : v.scene.textures)
        if (t.cube.empty())  // a cube map keeps its own (SceneRenderer::setSampler)
            if (auto s = drawSamplerMenu(t.name, v.renderer.sampler(t.name)))
                asked.samplerSets.emplace_back(t.name, *s);
    asked.meshEdited = v.scenePanel.draw(v.scene);
    ImGui::Separator();
    ImGui::TextWrapped("C: show %s   D: difference   G: GL calls", v.comparison.name());
    const char* mine = v.solution ? "the solution" : "yours";
    ImGui::Text("showing: %s%s", v.showingReference && v.comparison.any() ? v.comparison.name() : mine,
                v.showingDifference ? " (difference)" : "");
    if (v.showingDifference) ImGui::SliderFloat("gain", &v.gain, 1, 64);
    endPanel(v.lecture);
    return asked;
}

void drawErrorBanner(const std::string& error, int width, int height, bool lecture) {
    if (error.empty()) return;
    ImGui::GetBackgroundDrawList()->AddRectFilled(ImVec2(0, 0), ImVec2(float(width), float(height)),
                                                  IM_COL32(0, 0, 0, 150));
    ImGui::SetNextWindowPos(ImVec2(float(width) * 0.5f, 8), ImGuiCond_Always, ImVec2(0.5f, 0));
    ImGui::SetNextWindowSizeConstraints(ImVec2(float(width) * 0.5f, 0), ImVec2(float(width) - 16, float(height)));
    ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0.55f, 0.08f, 0.08f, 0.95f));
    beginPanel("compile error", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoInputs, lecture);
    ImGui::PushTextWrapPos(float(width) - 40);
    ImGui::TextUnformatted("Not compiled: the image is the last one that did.");
    ImGui::TextUnformatted(error.c_str());
    ImGui::PopTextWrapPos();
    endPanel(lecture);
    ImGui::PopStyleColor();
}

}  // namespace texmap
