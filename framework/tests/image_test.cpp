#include "framework/image.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "framework/procedural.h"
#include "framework/tests/test_util.h"

namespace texmap {
namespace {

TEST(Image, SavesAtomicallyAndLoadsBack) {
    test::TempDir dir;
    std::string path = dir.path + "/sub/grid.png";
    saveImage(makeUvGrid(32, 16), path);
    Image back = loadImage(path);
    EXPECT_EQ(back.width, 32);
    EXPECT_EQ(back.height, 16);
    EXPECT_FALSE(back.isFloat);
    EXPECT_EQ(largestDifference(back, makeUvGrid(32, 16)), 0.0) << "an 8-bit image comes back to the bit";
    // Nothing but the image itself is left in the folder.
    int files = 0;
    for (auto& e : std::filesystem::directory_iterator(dir.path + "/sub")) files++, (void)e;
    EXPECT_EQ(files, 1);
}

TEST(Image, CorruptAndTruncatedFilesAreReportedWithTheirName) {
    test::TempDir dir;
    std::string junk = dir.file("junk.png", "this is not a PNG at all");
    EXPECT_THROW(
        {
            try {
                loadImage(junk);
            } catch (const Error& e) {
                EXPECT_NE(std::string(e.what()).find("junk.png"), std::string::npos);
                throw;
            }
        },
        Error);
    std::string good = dir.path + "/good.png";
    saveImage(makeCheckerboard(64, 64, 8), good);
    std::string bytes;
    {
        std::ifstream in(good, std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(in), {});
    }
    std::string truncated = dir.file("truncated.png", bytes.substr(0, bytes.size() / 2));
    EXPECT_THROW(loadImage(truncated), Error);
    EXPECT_THROW(loadImage(dir.path + "/missing.png"), Error);
}

TEST(Image, FailedWriteLeavesNothingBehind) {
    test::TempDir dir;
    // A folder where the file should go makes the rename (or the write) fail.
    std::filesystem::create_directories(dir.path + "/taken.png/inside");
    EXPECT_ANY_THROW(saveImage(makeCheckerboard(8, 8, 2), dir.path + "/taken.png"));
    int files = 0;
    for (auto& e : std::filesystem::directory_iterator(dir.path)) files++, (void)e;
    EXPECT_EQ(files, 1);  // only the folder that was already there
}

// A file read once and then written again (a test's render, a screenshot)
// reads back as it is now, however soon after: nothing is kept of the first.
TEST(Image, AFileWrittenAgainReadsAsItIsNow) {
    test::TempDir dir;
    const std::string path = dir.path + "/again.png";
    for (int round = 0; round < 3; ++round) {
        const int size = 4 + 4 * round;
        Image image(size, size, 4, false);
        for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = i % 4 == 3 ? 1.0f : float(round) / 4;
        saveImage(image, path);
        Image read = loadImage(path);
        ASSERT_EQ(read.width, size) << "round " << round;
        ASSERT_EQ(read.height, size) << "round " << round;
        EXPECT_NEAR(read.pixels[0], float(round) / 4, 1.0 / 255) << "round " << round;
    }
}

TEST(Image, CountsNonFinitePixels) {
    Image image(3, 1, 4, true);
    const float ok[4] = {0, 0, 0, 1}, nan[4] = {0, NAN, 0, 1}, inf[4] = {0, 0, 0, INFINITY};
    image.set(0, 0, ok), image.set(1, 0, nan), image.set(2, 0, inf);
    EXPECT_EQ(countNonFinite(image), 2);
}

}  // namespace
}  // namespace texmap
