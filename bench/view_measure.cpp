#include "bench/view_measure.h"

#include "bench/metrics.h"
#include "bench/truth.h"
#include "framework/format.h"
#include "framework/procedural.h"
#include "framework/renderer.h"

namespace texmap::bench {

std::string measureLab1View(const ViewShown& v) {
    const std::string no = "Error against the ground truth: not for ";
    if (v.step > 5) return no + "a step that shows two pictures (steps 1 to 5 have one)";
    if (v.scene.objects.size() != 1 || v.scene.objects[0].mesh != "square") return no + "more than the one square";
    const TextureDesc* t = v.scene.texture("tex1");
    if (!t || !t->cube.empty()) return no + "a scene without a 2D tex1";
    if (t->sampler.wrapS != GL_REPEAT || t->sampler.wrapT != GL_REPEAT)
        return no + std::string("tex1's ") + wrapName(t->sampler.wrapS) + " / " + wrapName(t->sampler.wrapT) +
               ": the truth repeats";
    auto useTex2 = v.params.find("useTex2");
    if (v.scene.texture("tex2") && useTex2 != v.params.end() && useTex2->second > 0.5f)
        return no + "tex2 multiplied in";
    Image texture =
        t->procedural == "texelcode" ? makeTexelCodeLevels(t->width, t->height)[0] : loadTextureImage(v.scene, *t);
    if (t->rows == ImageRows::FlipToGL) texture = flipRows(texture);
    PlaneView view(v.scene, 0, v.picture.width, v.picture.height, texture.width, texture.height);
    Truth truth = groundTruth(view, texture);
    Errors e = errors(truth.picture, v.picture);
    long pixels = 0;
    for (unsigned char c : truth.picture.covered) pixels += c;
    if (!pixels) return no + "a view where no pixel lies wholly on the square";
    return format(
        "Against the ground truth (%ld pixels wholly on the square): RMSE %.2f, largest %.1f, in 8-bit steps%s", pixels,
        e.rmse * 255, e.largest * 255, truth.accepted() ? "" : " (the truth did not converge)");
}

}  // namespace texmap::bench
