// test_util.h: what the framework's tests share: a context per backend,
// a tiny textured-square program, temporary folders, and a private X server
// for window tests.
#pragma once
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "framework/context.h"
#include "framework/lab.h"
#include "framework/program.h"

namespace texmap::test {

// A fresh context on `backend`; skips the test only when that backend's
// library is not installed at all (any other failure fails the test).
std::unique_ptr<HeadlessContext> contextOrSkip(Backend backend);

// Draws `texture` (bound to unit 0) over the whole viewport with the
// lecture's square table (image row 0 at the top).
Program makeBlitProgram();
void drawFullScreenSquare();

// A new empty folder under the system temp folder, removed by the destructor.
struct TempDir {
    TempDir();
    ~TempDir();
    std::string path;
    std::string file(const std::string& name, const std::string& text) const;  // writes it, returns its path
};

// Makes DISPLAY point at an X server: the existing one, or a private Xvfb
// started for this process (stopped at exit). False if neither is possible.
bool ensureDisplay();

// The lab's solution shaders, or its student files where solutions/ is
// absent (the student export): the window tests need some real program.
std::string referenceShaders(const Lab& lab);
bool haveSolutions();

std::string backendParamName(const ::testing::TestParamInfo<Backend>& info);

}  // namespace texmap::test

namespace texmap {
// gtest prints each parameter; without this a Backend prints as raw bytes.
inline void PrintTo(Backend b, std::ostream* os) {
    *os << backendName(b);
}
}  // namespace texmap
