// view.h: where each pixel of a rendered plane lands in its texture, in
// double precision, under the exact perspective mapping the draw uses.
//
// The lecture's square lies in the plane z = 0 of its model space, so the
// whole chain model2world, world2eye, eye2clip restricted to that plane is
// one 3x3 homography from (x, y, 1) to clip (x, y, w). Its inverse takes a
// point of the window back to the square, and the square's texture table
// ((-1,-1) -> (0,1), (1,1) -> (1,0)) and the object's texMatrix take it on to
// texel coordinates.
#pragma once
#include <glm/glm.hpp>

#include "framework/scene.h"

namespace texmap::bench {

class PlaneView {
  public:
    // The scene's `object`-th object, which must be the square, drawn at
    // width x height pixels, textured by a texW x texH texture.
    PlaneView(const Scene& scene, int object, int width, int height, int texW, int texH);
    // Texel coordinates (u, v) (texel i spans [i, i + 1)) of the window point
    // (x, y), GL's window coordinates (y up, pixel centres at + 0.5); false
    // where that point is off the square or behind the eye.
    bool texelAt(double x, double y, glm::dvec2& uv) const;
    // True where the whole pixel (column c, row r counted from the top, as
    // in an Image) lies on the square: only such pixels are measured.
    bool covers(int c, int r) const;
    // The four corners of that pixel in texel coordinates (valid when covers()).
    void corners(int c, int r, glm::dvec2 out[4]) const;
    // The derivatives of (u, v) along window x and y at a point: what GL's
    // level of detail is computed from.
    void derivatives(double x, double y, glm::dvec2& dx, glm::dvec2& dy) const;
    int width() const { return width_; }
    int height() const { return height_; }

  private:
    glm::dmat3 window2model_, model2clip_, texMatrix_;
    int width_, height_, texW_, texH_;
};

}  // namespace texmap::bench
