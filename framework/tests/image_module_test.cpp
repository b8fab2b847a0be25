// The two image modules agree: the stb one the browser build links in reads
// every picture the labs ship to the pixels the OpenImageIO one reads, and
// what either writes both read alike. Its refusals say why.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "framework/error.h"
#include "framework/image.h"
#include "framework/image_module.h"
#include "framework/tests/test_util.h"

namespace texmap {
namespace {

namespace fs = std::filesystem;

const ImageModule& stbModule() {
    static const ImageModule* m = [] {
        void* handle = dlopen(TEXMAP_IMAGE_MODULE_STB, RTLD_NOW | RTLD_LOCAL);
        EXPECT_NE(handle, nullptr) << dlerror();
        auto entry = handle ? reinterpret_cast<const ImageModule* (*)()>(dlsym(handle, "texmapImageModule")) : nullptr;
        return entry ? entry() : nullptr;
    }();
    if (!m) throw Error("no stb image module at " TEXMAP_IMAGE_MODULE_STB);
    return *m;
}

Image stbRead(const std::string& path) {
    Image image;
    std::string error;
    EXPECT_TRUE(stbModule().read(path.c_str(), &image, &error)) << path << ": " << error;
    return image;
}

TEST(ImageModules, StbReadsEveryPictureTheLabsShipAsOpenImageIODoes) {
    int files = 0;
    for (const auto& e : fs::recursive_directory_iterator(std::string(TEXMAP_SOURCE_DIR) + "/labs")) {
        const std::string ext = e.path().extension().string();
        if (!e.is_regular_file() || (ext != ".png" && ext != ".jpg")) continue;
        Image native = loadImage(e.path().string()), stb = stbRead(e.path().string());
        ASSERT_EQ(stb.width, native.width) << e.path();
        ASSERT_EQ(stb.height, native.height) << e.path();
        ASSERT_EQ(stb.channels, native.channels) << e.path();
        EXPECT_EQ(stb.isFloat, native.isFloat) << e.path();
        EXPECT_TRUE(stb.pixels == native.pixels)
            << e.path() << ": largest difference " << largestDifference(stb, native);
        files++;
    }
    EXPECT_GE(files, 3);
}

// A translucent image written by each module reads back alike through both
// (alpha multiplied in, as OpenImageIO does, to within one 8-bit step); an
// opaque one, as every picture of the labs is, exactly as it was.
TEST(ImageModules, WhatEitherWritesBothReadAlike) {
    test::TempDir dir;
    for (bool opaque : {true, false}) {
        Image image(7, 5, 4, false);
        for (size_t i = 0; i < image.pixels.size(); ++i)
            image.pixels[i] = opaque && i % 4 == 3 ? 1.0f : unorm8ToFloat(uint8_t((i * 37) % 256));
        std::string error;
        const std::string byStb = dir.path + "/stb.png", temp = dir.path + "/.stb.tmp.png";
        ASSERT_TRUE(stbModule().write(&image, byStb.c_str(), temp.c_str(), &error)) << error;
        fs::rename(temp, byStb);
        const std::string byNative = dir.path + "/native.png";
        saveImage(image, byNative);
        const Image reads[4] = {loadImage(byStb), stbRead(byStb), loadImage(byNative), stbRead(byNative)};
        // Translucent: within one 8-bit step, the two libraries rounding the division by alpha their own ways.
        const double step = opaque ? 1e-6 : 1.01 / 255;
        for (const Image& r : reads) {
            EXPECT_LE(largestDifference(r, reads[0]), step) << (opaque ? "opaque" : "translucent");
            if (opaque) {
                EXPECT_TRUE(r.pixels == image.pixels) << "an opaque image round trips exactly";
            }
        }
    }
}

TEST(ImageModules, StbRefusesWhatItCannotDoAndSaysWhy) {
    test::TempDir dir;
    Image image(2, 2, 4, true);
    std::string error;
    const std::string exr = dir.path + "/x.exr", temp = dir.path + "/.x.tmp.exr";
    EXPECT_FALSE(stbModule().write(&image, exr.c_str(), temp.c_str(), &error));
    EXPECT_NE(error.find("writes .png and .hdr files, not '.exr'"), std::string::npos) << error;
    const std::string broken = dir.path + "/broken.png";
    std::ofstream(broken) << "\x89PNG\r\n\x1a\n not really";
    Image none;
    error.clear();
    EXPECT_FALSE(stbModule().read(broken.c_str(), &none, &error));
    EXPECT_EQ(error.rfind("cannot read image: ", 0), 0u) << error;
}

}  // namespace
}  // namespace texmap
