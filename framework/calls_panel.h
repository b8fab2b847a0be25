// calls_panel.h: the window's "GL calls" panel (G key): the calls that set up
// the current scene (lecture_calls.cpp), with the ones a menu change just
// made shown in place and highlighted, so a student sees which call a
// setting is.
#pragma once
#include <string>
#include <vector>

#include "framework/lecture_calls.h"

namespace texmap {

class CallsPanel {
  public:
    // The calls of a scene's set-up and first draw: the list, none highlighted.
    void setup(const GlCallLog& log);
    // Calls just made by a change: each replaces the call to the same
    // function with the same leading arguments (glTexParameteri(GL_TEXTURE_2D,
    // GL_TEXTURE_MIN_FILTER, ...) replaces the MIN_FILTER line), or, if there
    // is none, joins the end. Those whose text is new are the highlighted ones.
    void changed(const GlCallLog& log);
    const std::vector<std::string>& calls() const { return calls_; }
    bool highlighted(size_t i) const { return i < lit_.size() && lit_[i]; }
    // The list as text, a highlighted call marked with "> ": what the window
    // prints to the terminal when the list changes.
    std::string text() const;
    // Draws it as an ImGui window at the right of a window `width` wide.
    void draw(int width, bool lecture, bool* open) const;

  private:
    std::vector<std::string> calls_;
    std::vector<bool> lit_;
};

}  // namespace texmap
