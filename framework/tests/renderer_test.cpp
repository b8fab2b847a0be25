// The renderer makes only what a scene needs: textures it names, mip levels
// only for a mipmapped filter, depth only for solid objects.
#include "framework/renderer.h"

#include <gtest/gtest.h>
#ifdef __linux__
#include <link.h>
#endif

#include <cstring>
#include <filesystem>

#include "framework/context.h"
#include "framework/lab.h"
#include "framework/tests/test_util.h"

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

#ifdef __linux__
// Whether a library whose file name holds `name` is mapped into this process
// (dl_iterate_phdr: Linux).
bool mapped(const char* name) {
    struct Search {
        const char* name;
        bool found;
    } search{name, false};
    dl_iterate_phdr(
        [](dl_phdr_info* info, size_t, void* data) {
            auto* s = static_cast<Search*>(data);
            if (info->dlpi_name && std::strstr(info->dlpi_name, s->name)) s->found = true;
            return 0;
        },
        &search);
    return search.found;
}

// Drawing a procedural scene touches no image file, so OpenImageIO's 260
// libraries stay out of the process until a file is written.
TEST(Renderer, AProcessThatOnlyDrawsNeverOpensOpenImageIO) {
    ASSERT_FALSE(mapped("libOpenImageIO")) << "the test program itself must not link it";
    auto context = createHeadless();
    const Lab& lab = findLab("01-filters");
    ProgramCache programs(lab.programFiles(test::referenceShaders(lab)));
    Image image = renderScene(loadScene(lab.scenePath("plane")), lab, programs, 5);
    EXPECT_FALSE(imageFilesLoaded());
    EXPECT_FALSE(mapped("libOpenImageIO"));
    test::TempDir dir;
    saveImage(image, dir.path + "/plane.png");
    EXPECT_TRUE(mapped("libOpenImageIO")) << "saving opens it";
    EXPECT_EQ(largestDifference(loadImage(dir.path + "/plane.png"), image), 0.0);
}
#endif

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
