#include "bench/view.h"

#include "framework/error.h"

namespace texmap::bench {

PlaneView::PlaneView(const Scene& scene, int object, int width, int height, int texW, int texH)
    : width_(width), height_(height), texW_(texW), texH_(texH) {
    const ObjectDesc& o = scene.objects.at(size_t(object));
    if (o.mesh != "square") throw Error(scene.path + ": the bench measures the square only, not '" + o.mesh + "'");
    glm::dmat4 model2clip = glm::dmat4(o.model2world);
    if (scene.hasCamera)
        model2clip = glm::dmat4(scene.camera.eye2clip(float(width) / float(height))) *
                     glm::dmat4(scene.camera.world2eye()) * model2clip;
    // Columns x, y and w of the model point (x, y, 0, 1); rows x, y and w of clip.
    for (int c = 0; c < 3; ++c) {
        int from = c == 2 ? 3 : c;
        model2clip_[c] = glm::dvec3(model2clip[from][0], model2clip[from][1], model2clip[from][3]);
    }
    // Window to normalized device coordinates, then back through the homography.
    glm::dmat3 window2ndc(2.0 / width, 0, 0, 0, 2.0 / height, 0, -1, -1, 1);
    window2model_ = glm::inverse(model2clip_) * window2ndc;
    texMatrix_ = glm::dmat3(o.texMatrix);
}

bool PlaneView::texelAt(double x, double y, glm::dvec2& uv) const {
    glm::dvec3 m = window2model_ * glm::dvec3(x, y, 1);
    if (m.z == 0) return false;
    glm::dvec2 p(m.x / m.z, m.y / m.z);
    if ((model2clip_ * glm::dvec3(p, 1)).z <= 0 || std::abs(p.x) > 1 || std::abs(p.y) > 1) return false;
    glm::dvec3 st = texMatrix_ * glm::dvec3((p.x + 1) / 2, (1 - p.y) / 2, 1);
    uv = glm::dvec2(st.x * texW_, st.y * texH_);
    return true;
}

bool PlaneView::covers(int c, int r) const {
    glm::dvec2 uv;
    double y = height_ - 1 - r;
    return texelAt(c, y, uv) && texelAt(c + 1, y, uv) && texelAt(c, y + 1, uv) && texelAt(c + 1, y + 1, uv);
}

void PlaneView::corners(int c, int r, glm::dvec2 out[4]) const {
    double y = height_ - 1 - r;
    texelAt(c, y, out[0]), texelAt(c + 1, y, out[1]), texelAt(c, y + 1, out[2]), texelAt(c + 1, y + 1, out[3]);
}

void PlaneView::derivatives(double x, double y, glm::dvec2& dx, glm::dvec2& dy) const {
    // The mapping is a ratio of linear functions: central differences over a
    // thousandth of a pixel are off by about 1e-6 of the derivative.
    const double h = 1e-3;
    glm::dvec2 a, b, c, d;
    texelAt(x - h, y, a), texelAt(x + h, y, b), texelAt(x, y - h, c), texelAt(x, y + h, d);
    dx = (b - a) / (2 * h), dy = (d - c) / (2 * h);
}

}  // namespace texmap::bench
