#include "framework/scene.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "framework/error.h"
#include "framework/scene_panel.h"
#include "framework/tests/test_util.h"

namespace texmap {
namespace {

const char* kGood = R"(lab = "01-filters"
[image]
width = 64
height = 32
step = 2

[camera]
eye = [0, 1, 3]

[[texture]]
name = "tex1"
procedural = "checker"
min_filter = "nearest"
wrap_s = "mirrored_repeat"

[[object]]
mesh = "sphere"
translate = [1, 0, 0]
textures = ["tex1"]

[params]
gain = 2.5
)";

TEST(Scene, ParsesEveryTable) {
    Scene s = parseScene(kGood, "good.toml");
    EXPECT_EQ(s.lab, "01-filters");
    EXPECT_EQ(s.width, 64);
    EXPECT_EQ(s.height, 32);
    EXPECT_EQ(s.step, 2);
    EXPECT_TRUE(s.hasCamera);
    ASSERT_EQ(s.textures.size(), 1u);
    EXPECT_EQ(s.textures[0].sampler.minFilter, GLenum(GL_NEAREST));
    EXPECT_EQ(s.textures[0].sampler.wrapS, GLenum(GL_MIRRORED_REPEAT));
    EXPECT_EQ(s.textures[0].sampler.wrapT, GLenum(GL_REPEAT));
    ASSERT_EQ(s.objects.size(), 1u);
    EXPECT_EQ(s.objects[0].model2world[3], glm::vec4(1, 0, 0, 1));
    EXPECT_TRUE(s.depth) << "a sphere needs a depth buffer";
    EXPECT_DOUBLE_EQ(s.param("gain", 0), 2.5);
}

TEST(Scene, FilterNamesAreKnownOrRefused) {
    EXPECT_STREQ(filterName(GL_LINEAR_MIPMAP_LINEAR), "linear_mipmap_linear");
    EXPECT_STREQ(filterName(GL_NEAREST), "nearest");
    EXPECT_THROW(filterName(GL_REPEAT), Error) << "a wrap mode is no filter, and must not read as trilinear";
}

TEST(Scene, FlatSquareNeedsNoDepthBuffer) {
    Scene s = parseScene("[[object]]\nmesh = \"square\"\n", "flat.toml");
    EXPECT_FALSE(s.depth);
    EXPECT_FALSE(s.hasCamera);
}

struct BadScene {
    const char* text;
    const char* where;  // "line:column"
    const char* says;
    const char* name;  // the case's name in test output
};
// gtest prints a parameter on each run; without this it prints raw bytes.
void PrintTo(const BadScene& bad, std::ostream* os) {
    *os << bad.name;
}

class MalformedScene : public ::testing::TestWithParam<BadScene> {};

TEST_P(MalformedScene, IsRejectedWithFileLineAndColumn) {
    const BadScene& bad = GetParam();
    try {
        parseScene(bad.text, "labs/x/scenes/bad.toml");
        FAIL() << "accepted:\n" << bad.text;
    } catch (const Error& e) {
        std::string message = e.what();
        EXPECT_EQ(message.rfind(std::string("labs/x/scenes/bad.toml:") + bad.where + ": ", 0), 0u) << message;
        EXPECT_NE(message.find(bad.says), std::string::npos) << message;
    }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, MalformedScene,
    ::testing::Values(
        BadScene{"[image]\nwidth = 64\nheight = = 3\n", "3:10", "", "TomlSyntax"},  // TOML syntax
        BadScene{"[image]\nwidht = 64\n[[object]]\nmesh = \"square\"\n", "2:1", "unknown key 'image.widht'",
                 "MisspeltKey"},
        BadScene{"[image]\nwidth = \"big\"\n", "2:9", "must be an integer", "WidthNotAnInteger"},
        BadScene{"[image]\nwidth = 100000\n", "2:9", "out of range", "WidthOutOfRange"},
        BadScene{"[[object]]\nmesh = \"teapot\"\n", "2:8", "unknown mesh 'teapot'", "UnknownMesh"},
        BadScene{"[[object]]\nscale = [1, 1, 1]\n", "1:1", "missing required key 'object.mesh'", "ObjectWithoutMesh"},
        BadScene{"[[object]]\nmesh = \"square\"\ntextures = [\"nope\"]\n", "3:13", "no [[texture]] named 'nope'",
                 "UnknownTextureName"},
        BadScene{"[[texture]]\nname = \"t\"\nprocedural = \"checker\"\nmin_filter = \"bilinear\"\n", "4:14",
                 "unknown min filter 'bilinear'", "UnknownMinFilter"},
        BadScene{"[[texture]]\nname = \"t\"\n", "1:1", "exactly one of 'file', 'procedural' or 'cube'",
                 "TextureWithoutSource"},
        BadScene{"[[texture]]\nname = \"t\"\nprocedural = \"checker\"\nsize = [0, 4]\n", "4:8", "texture.size",
                 "ZeroTextureSize"},
        BadScene{"[camera]\neye = [0, 0]\n", "2:7", "array of 3 numbers", "EyeWithTwoNumbers"},
        BadScene{"[camera]\neye = [0, 1, 0]\nup = [0, 1, 0]\n", "1:1", "on one line", "UpAlongTheView"},
        BadScene{"[[object]]\nmesh = \"square\"\nscale = [1, 0, 1]\n", "1:1", "scale must not be zero", "ZeroScale"},
        BadScene{"[params]\ngain = true\n[[object]]\nmesh = \"square\"\n", "2:8", "must be a finite number",
                 "ParamNotANumber"},
        BadScene{"image = 3\n", "1:9", "[image] must be a table", "ImageNotATable"},
        BadScene{"[image]\nwidth = 8\n", "1:1", "at least one [[object]]", "NoObject"}),
    [](const ::testing::TestParamInfo<BadScene>& info) { return std::string(info.param.name); });

TEST(Scene, MissingFileIsNamed) {
    try {
        loadScene("/nonexistent/scene.toml");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.toml"), std::string::npos);
    }
}

TEST(Scene, TextureFilesResolveAgainstTheSceneFolder) {
    Scene s = parseScene("[[texture]]\nname = \"t\"\nfile = \"../assets/a.png\"\n[[object]]\nmesh = \"square\"\n",
                         "labs/02-faces/scenes/s.toml");
    EXPECT_EQ(s.textures[0].file, "labs/02-faces/assets/a.png");
}

TEST(Scene, EveryShippedSceneLoads) {
    int count = 0;
    for (const auto& lab : std::filesystem::directory_iterator(std::string(TEXMAP_SOURCE_DIR) + "/labs")) {
        if (!std::filesystem::is_directory(lab.path() / "scenes")) continue;
        for (const auto& f : std::filesystem::directory_iterator(lab.path() / "scenes")) {
            if (f.path().extension() != ".toml") continue;
            EXPECT_NO_THROW(loadScene(f.path().string())) << f.path();
            count++;
        }
    }
    EXPECT_GT(count, 0);
}

// Lab 3's cube map: six [[texture]]s by name, in GL's face order.
TEST(Scene, ACubeMapNamesSixTexturesAndNothingElse) {
    std::string faces;
    for (int k = 0; k < 6; ++k)
        faces += "[[texture]]\nname = \"f" + std::to_string(k) + "\"\nprocedural = \"uvgrid\"\n";
    const std::string object = "[[object]]\nmesh = \"sphere\"\ntextures = [\"sky\"]\n";
    Scene s = parseScene(
        faces + "[[texture]]\nname = \"sky\"\ncube = [\"f0\", \"f1\", \"f2\", \"f3\", \"f4\", \"f5\"]\n" + object,
        "cube.toml");
    ASSERT_NE(s.texture("sky"), nullptr);
    EXPECT_EQ(s.texture("sky")->cube, (std::vector<std::string>{"f0", "f1", "f2", "f3", "f4", "f5"}));
    auto message = [&](const std::string& sky) {
        try {
            parseScene(faces + "[[texture]]\nname = \"sky\"\n" + sky + object, "cube.toml");
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message("cube = [\"f0\", \"f1\"]\n").find("cube.toml:21:8: texture.cube must name six"),
              std::string::npos)
        << message("cube = [\"f0\", \"f1\"]\n");
    EXPECT_NE(message("cube = [\"f0\", \"f1\", \"f2\", \"f3\", \"f4\", \"nine\"]\n").find("cube face 'nine'"),
              std::string::npos);
    EXPECT_NE(message("cube = [\"f0\", \"f1\", \"f2\", \"f3\", \"f4\", \"f5\"]\nprocedural = \"checker\"\n")
                  .find("exactly one of 'file', 'procedural' or 'cube'"),
              std::string::npos);
}

// The window's picture controls turn the axes as loaded, never drift them.
TEST(ScenePanel, TurningAPictureKeepsItsAxesUnitAndPerpendicular) {
    PictureDesc loaded;
    loaded.axisX = glm::vec3(1, 0, 0), loaded.axisY = glm::vec3(0, -1, 0);
    PictureDesc p = loaded;
    turnPicture(loaded, 90, 0, p);
    EXPECT_NEAR(glm::distance(p.axisX, glm::vec3(0, 0, -1)), 0, 1e-6);  // x turns to -z about +y
    EXPECT_NEAR(glm::distance(p.axisY, glm::vec3(0, -1, 0)), 0, 1e-6);
    for (float yaw : {-180.0f, -37.0f, 0.0f, 123.0f})
        for (float roll : {-90.0f, 10.0f, 180.0f}) {
            turnPicture(loaded, yaw, roll, p);
            EXPECT_NEAR(glm::length(p.axisX), 1, 1e-6);
            EXPECT_NEAR(glm::length(p.axisY), 1, 1e-6);
            EXPECT_NEAR(glm::dot(p.axisX, p.axisY), 0, 1e-6);
        }
    turnPicture(loaded, 0, 90, p);  // a quarter roll: rows run along world -x
    EXPECT_NEAR(glm::distance(p.axisY, glm::vec3(-1, 0, 0)), 0, 1e-6) << p.axisY.x << " " << p.axisY.y;
}

}  // namespace
}  // namespace texmap
