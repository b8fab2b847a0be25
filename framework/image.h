// image.h: images in memory, and image files in and out.
//
// An Image holds float pixels, row 0 at the top as in every image file; the
// flip to GL's bottom-up rows happens only where pixels cross into or out of
// GL. An 8-bit image (a PNG, an RGBA8 framebuffer) keeps its values exactly
// k/255, so it goes back to the same bytes.
//
// Files go through OpenImageIO, which lives in a module of its own
// (image_module.cpp), opened the first time a file is read or written:
// Debian's OpenImageIO brings in some 260 shared libraries, and a process
// that never touches a file (`texmap info`, a worker that only compiles and
// draws, a window of procedural textures) should not wait for them.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace texmap {

struct Image {
    int width = 0, height = 0, channels = 0;
    bool isFloat = false;       // float or half pixels; otherwise 8-bit, every value k/255
    std::vector<float> pixels;  // row by row from the top, channels interleaved

    Image() = default;
    // All channels 0.
    Image(int width, int height, int channels, bool isFloat);

    bool empty() const { return pixels.empty(); }
    float* at(int x, int y) { return &pixels[index(x, y)]; }
    const float* at(int x, int y) const { return &pixels[index(x, y)]; }
    // Stores `channels` values from p, rounded to 8 bits unless isFloat.
    void set(int x, int y, const float* p);
    // Copies n channels into p; those the image lacks are 0.
    void get(int x, int y, float* p, int n) const;

  private:
    size_t index(int x, int y) const { return (size_t(y) * size_t(width) + size_t(x)) * size_t(channels); }
};

// 8-bit values as OpenImageIO converts them, so a file read here and an
// image made here agree to the last bit.
inline float unorm8ToFloat(uint8_t k) {
    return float(k) * (1.0f / 255.0f);
}
// Rounded and clamped to [0, 1] as OpenImageIO does; NaN gives 0.
inline uint8_t floatToUnorm8(float v) {
    if (!(v == v)) return 0;
    float s = v * 255.0f + 0.5f;
    return uint8_t(s < 0 ? 0 : s > 255 ? 255 : s);
}

// Any channel count in, RGBA out: grey is copied to R, G and B, grey-alpha's
// second channel is alpha, a missing alpha becomes 1.
Image toRGBA(const Image& image);
// Rows in the other order (GL's bottom-up against the files' top-down).
Image flipRows(const Image& image);
// The largest difference of any channel of any pixel; infinity when sizes or
// channel counts differ, or a NaN sits where the other has none.
double largestDifference(const Image& a, const Image& b);

// Reads PNG, JPEG, EXR, ... fully into memory. Throws Error naming the file
// when it is missing, truncated or not an image.
Image loadImage(const std::string& path);
// Writes to a temporary file beside `path`, then renames it into place, so a
// crash or a full disk never leaves a half-written image behind. 8-bit images
// are written as 8 bits, float ones in the format's best float (or as 8 bits
// where it has none: PNG, JPEG).
void saveImage(const Image& image, const std::string& path);
// Pixels with any NaN or infinite channel.
long countNonFinite(const Image& image);

// Starts opening OpenImageIO on a thread of its own, for a process that will
// read or write a file soon and has other work to do first. loadImage and
// saveImage wait for it.
void startLoadingImageFiles();
// Waits for a load that startLoadingImageFiles began. Call it before fork():
// a child copies the dynamic loader's lock as it is, and one copied while
// another thread held it is never let go. (Not a pthread_atfork handler:
// older glibc and macOS hold their own lock while those run, and a library
// the thread is opening may register one of its own.)
void finishLoadingImageFiles();
// Whether OpenImageIO has been opened in this process (a test checks that a
// process that only draws never opens it).
bool imageFilesLoaded();

}  // namespace texmap
