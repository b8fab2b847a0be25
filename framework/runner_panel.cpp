#include "framework/runner_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <optional>
#include <set>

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
    auto combo = [](const char* label, GLenum& value, const std::vector<GLenum>& choices, auto nameOf) {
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
    std::vector<GLenum> wraps = {GL_REPEAT, GL_MIRRORED_REPEAT, GL_CLAMP_TO_EDGE};
    if (!webGlRules()) wraps.push_back(GL_CLAMP_TO_BORDER);
    combo("wrap s", s.wrapS, wraps, wrapName);
    combo("wrap t", s.wrapT, wraps, wrapName);
    ImGui::SliderFloat("anisotropy", &s.anisotropy, 1, std::max(1.0f, maxAnisotropy()));
    if (webGlRules())
        ImGui::TextDisabled("WebGL 2 has no GL_CLAMP_TO_BORDER\nand no LOD bias: run natively for them");
    else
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
    if (v.room) ImGui::Checkbox("room (O): the hung pictures, where they hang", v.room);
    asked.meshEdited = v.scenePanel.draw(v.scene);
    ImGui::Separator();
    ImGui::TextWrapped("C: show %s   D: difference   G: GL calls", v.comparison.name());
    if (v.inspects) ImGui::TextWrapped("Right click (or hold I over) a pixel: its numbers, and the rays drawn");
    const char* mine = v.solution ? "the solution" : "yours";
    ImGui::Text("showing: %s%s", v.showingReference && v.comparison.any() ? v.comparison.name() : mine,
                v.showingDifference ? " (difference)" : "");
    if (v.showingDifference) ImGui::SliderFloat("gain", &v.gain, 1, 64);
    endPanel(v.lecture);
    return asked;
}

bool drawInspectionPanel(const Inspection& in, int width, int height, bool lecture) {
    // At the right, as wide as its table, at most half the window.
    ImGui::SetNextWindowPos(ImVec2(float(width) - 8, 8), ImGuiCond_Always, ImVec2(1, 0));
    ImGui::SetNextWindowSizeConstraints(ImVec2(float(width) * 0.6f, 0),
                                        ImVec2(float(width) * 0.6f, float(height) * 0.7f));
    bool open = true;
    beginPanel("inspector", &open, ImGuiWindowFlags_AlwaysAutoResize, lecture);
    ImGui::TextWrapped("%s", in.heading.c_str());
    const ImVec4 red(1, 0.4f, 0.4f, 1), dim = ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled);
    if (!in.error.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, red);
        ImGui::TextWrapped("%s", in.error.c_str());
        ImGui::PopStyleColor();
    } else if (!in.covered) {
        ImGui::TextWrapped("The object does not cover this pixel: only the background is drawn there.");
    }
    if (in.error.empty() && in.covered) {
        const bool besides = std::any_of(in.quantities.begin(), in.quantities.end(),
                                         [](const InspectedQuantity& q) { return !q.solution.empty(); });
        // Columns share the panel's width; a long name or value wraps in its cell.
        // Values to four digits, as the handouts print them.
        if (ImGui::BeginTable("quantities", besides ? 4 : 3,
                              ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_RowBg)) {
            ImGui::TableSetupColumn("quantity", ImGuiTableColumnFlags_WidthStretch, 3);
            ImGui::TableSetupColumn("yours", ImGuiTableColumnFlags_WidthStretch, 2.2f);
            if (besides) ImGui::TableSetupColumn("solution", ImGuiTableColumnFlags_WidthStretch, 2.2f);
            ImGui::TableSetupColumn("", ImGuiTableColumnFlags_WidthStretch, 1.6f);
            ImGui::TableHeadersRow();
            // A picture the ray misses keeps one row, its s and why; the rest is for hits.
            std::set<std::string> missed;
            for (const InspectedQuantity& q : in.quantities)
                if (q.name.size() > 3 && q.name.compare(q.name.size() - 3, 3, ": s") == 0 &&
                    q.note.rfind("miss", 0) == 0)
                    missed.insert(q.name.substr(0, q.name.size() - 1));
            for (const InspectedQuantity& q : in.quantities) {
                const size_t colon = q.name.rfind(": ");
                if (colon != std::string::npos && missed.count(q.name.substr(0, colon + 2)) &&
                    q.name.compare(colon, std::string::npos, ": s") != 0 && !q.differs)
                    continue;
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextWrapped("%s", q.name.c_str());
                ImGui::TableNextColumn();
                if (q.differs) ImGui::PushStyleColor(ImGuiCol_Text, red);
                ImGui::TextWrapped("%s", q.yours.empty() ? "-" : showNumbers(q.yours, 4).c_str());
                if (q.differs) ImGui::PopStyleColor();
                if (besides) {
                    ImGui::TableNextColumn();
                    ImGui::TextWrapped("%s", showNumbers(q.solution, 4).c_str());
                }
                ImGui::TableNextColumn();
                ImGui::PushStyleColor(ImGuiCol_Text, dim);
                ImGui::TextWrapped("%s", q.note.c_str());
                ImGui::PopStyleColor();
            }
            ImGui::EndTable();
        }
        if (!in.checks.empty()) ImGui::TextColored(dim, "checks that need no answer");
        for (const InspectedCheck& c : in.checks) {
            ImGui::TextColored(c.holds ? ImVec4(0.5f, 0.9f, 0.5f, 1) : red, "%s", c.holds ? "ok   " : "FAILS");
            ImGui::SameLine();
            ImGui::TextWrapped("%s: %s", c.what.c_str(), c.detail.c_str());
        }
    }
    endPanel(lecture);
    return open;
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
