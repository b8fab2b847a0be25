// The renderer makes only what a scene needs: textures it names, mip levels
// only for a mipmapped filter, depth only for solid objects.
#include "renderer.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "context.h"
#include "lab.h"
#include "test_util.h"

namespace texmap {
namespace {

TEST(Renderer, CreatesOnlyWhatTheSceneNeeds) {
    auto context = createHeadless();
    const Lab& lab = findLab("01-filters");
    ProgramCache programs(lab.programFiles(test::referenceShaders(lab)));
    auto stats = [&](const char* scene) {
        RenderStats s;
        renderScene(loadScene(lab.scenePath(scene)), lab, programs, 5, &s);
        return s;
    };
    RenderStats closeup = stats("closeup");
    EXPECT_EQ(closeup.textures, 1);
    EXPECT_EQ(closeup.mipChains, 0) << "a linear min filter needs no mip levels";
    EXPECT_EQ(closeup.meshes, 1);
    EXPECT_FALSE(closeup.depth) << "a flat square needs no depth buffer";
    EXPECT_EQ(stats("plane").mipChains, 1);
    EXPECT_EQ(stats("two-textures").textures, 2);
    const Lab& faces = findLab("02-faces");
    ProgramCache sphere(faces.programFiles(test::referenceShaders(faces)));
    RenderStats s;
    renderScene(loadScene(faces.scenePath("seam")), faces, sphere, 4, &s);
    EXPECT_TRUE(s.depth);
}

// The grader picks a worker's first program from the scene file alone; it
// must be the program the renderer then asks for.
TEST(Renderer, DefinesFromTheSceneFileAreTheRenderersOwn) {
    auto context = createHeadless();
    int checked = 0;
    for (const Lab& lab : allLabs())
        for (const auto& e : std::filesystem::directory_iterator(lab.folder() + "/scenes")) {
            Scene scene = loadScene(e.path().string());
            SceneRenderer renderer(scene, lab);
            for (int step = 1; step <= lab.lastStep(); ++step, ++checked)
                EXPECT_EQ(sceneDefines(scene, lab, step), renderer.defines(step)) << e.path() << " step " << step;
        }
    EXPECT_GT(checked, 100);
}

}  // namespace
}  // namespace texmap
