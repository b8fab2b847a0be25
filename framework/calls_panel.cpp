#include "framework/calls_panel.h"

#include <imgui.h>

#include <algorithm>

#include "framework/panel_text.h"

namespace texmap {

void CallsPanel::setup(const GlCallLog& log) {
    calls_ = log.calls;
    lit_.assign(calls_.size(), false);
}

// "glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)" ->
// "glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, ": the call and
// every argument but its value.
static std::string withoutValue(const std::string& call) {
    size_t brace = call.rfind(", {");  // a vector value: {r, g, b, a}
    size_t comma = brace != std::string::npos ? brace : call.rfind(", ");
    size_t open = call.find('(');
    if (comma == std::string::npos || comma < open) return call.substr(0, open + 1);
    return call.substr(0, comma + 2);
}

// For each call, the texture bound when it was made ("" before any): the
// glTexParameter calls of two textures differ only in that.
static std::vector<std::string> boundTextures(const std::vector<std::string>& calls) {
    std::vector<std::string> bound;
    std::string current;
    for (const std::string& call : calls) {
        if (call.rfind("glBindTexture(", 0) == 0) current = call;
        bound.push_back(current);
    }
    return bound;
}

void CallsPanel::changed(const GlCallLog& log) {
    lit_.assign(calls_.size(), false);
    const std::vector<std::string> made = boundTextures(log.calls);
    std::vector<std::string> bound = boundTextures(calls_);
    for (size_t c = 0; c < log.calls.size(); ++c) {
        const std::string& call = log.calls[c];
        const std::string key = withoutValue(call);
        size_t i = 0;
        while (i < calls_.size() && !(withoutValue(calls_[i]) == key && bound[i] == made[c])) ++i;
        if (i == calls_.size()) calls_.push_back(""), lit_.push_back(false), bound.push_back(made[c]);
        // A change remakes every sampler call; only those with a new value light up.
        lit_[i] = lit_[i] || calls_[i] != call;
        calls_[i] = call;
    }
}

std::string CallsPanel::text() const {
    std::string out;
    for (size_t i = 0; i < calls_.size(); ++i) out += (highlighted(i) ? "> " : "  ") + calls_[i] + "\n";
    return out;
}

void CallsPanel::draw(int width, bool lecture, bool* open) const {
    const float w = lecture ? 900.0f : 730.0f;
    ImGui::SetNextWindowPos(ImVec2(std::max(8.0f, float(width) - w - 8.0f), 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(w, 0), ImGuiCond_FirstUseEver);
    beginPanel("GL calls (framework/lecture_calls.cpp)", open, 0, lecture);
    ImGui::TextDisabled("what set this scene up; a change in the menu shows here in yellow");
    for (size_t i = 0; i < calls_.size(); ++i) {
        if (highlighted(i))
            ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.2f, 1.0f), "%s", calls_[i].c_str());
        else
            ImGui::TextUnformatted(calls_[i].c_str());
    }
    endPanel(lecture);
}

}  // namespace texmap
