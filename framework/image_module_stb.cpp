// image_module_stb.cpp: the image module (image_module.h) without
// OpenImageIO, for the browser build, where OpenImageIO does not go: PNG,
// JPEG, BMP, TGA and Radiance HDR read with Debian's stb_image, PNG and HDR
// written with stb_image_write. Alpha is handled as OpenImageIO handles it
// (colours multiplied by alpha in memory, divided again in the file), so
// both builds see the same pixels. Headers from the distribution (libstb-dev);
// nothing of theirs is kept in this repository. Natively it is built beside
// the OpenImageIO module, and a test holds the two to the same pixels.
#include <cstdio>
#include <filesystem>
#include <string>

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_FAILURE_USERMSG
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include "framework/image_module.h"

namespace {

std::string lower(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

bool readImage(const char* path, texmap::Image* image, std::string* error) {
    int w = 0, h = 0, n = 0;
    const bool hdr = stbi_is_hdr(path) != 0, deep = stbi_is_16_bit(path) != 0;
    void* data = hdr    ? static_cast<void*>(stbi_loadf(path, &w, &h, &n, 0))
                 : deep ? static_cast<void*>(stbi_load_16(path, &w, &h, &n, 0))
                        : static_cast<void*>(stbi_load(path, &w, &h, &n, 0));
    if (!data) {
        const char* why = stbi_failure_reason();
        *error = std::string("cannot read image: ") + (why ? why : "not an image stb_image reads");
        return false;
    }
    if (w <= 0 || h <= 0 || n <= 0) {
        stbi_image_free(data);
        *error = "image has no pixels";
        return false;
    }
    image->width = w, image->height = h, image->channels = n, image->isFloat = hdr;
    const size_t count = size_t(w) * size_t(h) * size_t(n);
    image->pixels.resize(count);
    for (size_t i = 0; i < count; ++i)
        image->pixels[i] = hdr    ? static_cast<const float*>(data)[i]
                           : deep ? texmap::unorm8ToFloat(texmap::floatToUnorm8(
                                        float(static_cast<const stbi_us*>(data)[i]) / 65535.0f))  // 8 bits, as natively
                                  : texmap::unorm8ToFloat(static_cast<const stbi_uc*>(data)[i]);
    stbi_image_free(data);
    // As OpenImageIO reads a file with alpha: its colours multiplied by it.
    if (!hdr && (n == 2 || n == 4))
        for (size_t i = 0; i < count; i += size_t(n))
            for (int c = 0; c < n - 1; ++c) image->pixels[i + size_t(c)] *= image->pixels[i + size_t(n - 1)];
    return true;
}

bool writeImage(const texmap::Image* image, const char* path, const char* temp, std::string* error) {
    const std::string extension = lower(std::filesystem::path(path).extension().string());
    const int w = image->width, h = image->height, n = image->channels;
    if (extension == ".hdr") {
        if (n != 3 && n != 4) {
            *error = "cannot write image: a .hdr file holds RGB (or RGBA), not " + std::to_string(n) + " channels";
            return false;
        }
        if (stbi_write_hdr(temp, w, h, n, image->pixels.data())) return true;
        *error = "cannot write image: stb_image_write refused the .hdr file";
        return false;
    }
    if (extension != ".png") {
        *error = "cannot write image: this build writes .png and .hdr files, not '" + extension + "'";
        return false;
    }
    // And as it writes one: the colours divided by alpha again (where there is any).
    std::vector<unsigned char> bytes(image->pixels.size());
    for (size_t i = 0; i < bytes.size(); ++i) {
        float v = image->pixels[i];
        const size_t channel = i % size_t(n), alpha = i - channel + size_t(n - 1);
        if ((n == 2 || n == 4) && channel != size_t(n - 1) && image->pixels[alpha] > 0) v /= image->pixels[alpha];
        bytes[i] = texmap::floatToUnorm8(v);
    }
    if (stbi_write_png(temp, w, h, n, bytes.data(), w * n)) return true;
    *error = "cannot write image: stb_image_write refused the .png file";
    return false;
}

const texmap::ImageModule kModule = {texmap::kImageModuleVersion, readImage, writeImage};

}  // namespace

extern "C" const texmap::ImageModule* texmapImageModule() {
    return &kModule;
}
