// image_module.h: the door between the framework and OpenImageIO. The module
// (image_module.cpp, built as a loadable module of its own) is the only code
// that includes OpenImageIO; image.cpp opens it with dlopen at first use.
#pragma once
#include <string>

#include "framework/image.h"

namespace texmap {

struct ImageModule {
    int version;  // kImageModuleVersion: a stale module from another build is refused
    // Fills `image`; false, with `error` set, when the file cannot be read.
    bool (*read)(const char* path, Image* image, std::string* error);
    // Writes `image` to `temp` in the format `path`'s extension names; false,
    // with `error` set, when there is no such writer or it refuses the image.
    bool (*write)(const Image* image, const char* path, const char* temp, std::string* error);
};

constexpr int kImageModuleVersion = 1;

}  // namespace texmap

// The one symbol image.cpp looks up.
extern "C" const texmap::ImageModule* texmapImageModule();
