// image_module.cpp: every file read and write, through OpenImageIO. Built as
// a module that image.cpp opens at first use (image.h says why); it uses
// nothing of the framework but the Image struct's fields, so it links
// nothing of ours.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>

#include <filesystem>

#include "framework/image_module.h"

namespace {

namespace OIIO = ::OIIO;  // OpenImageIO's own alias in every version from 2.2 on

bool isFloatType(OIIO::TypeDesc t) {
    return t.basetype == OIIO::TypeDesc::HALF || t.basetype == OIIO::TypeDesc::FLOAT ||
           t.basetype == OIIO::TypeDesc::DOUBLE;
}

// One thread: the images here are small, and starting OpenImageIO's pool of
// threads costs more than it saves.
void useOneThread() {
    static const bool once = OIIO::attribute("threads", 1);
    (void)once;
}

// Straight from the file, not through OpenImageIO's image cache: the cache
// would hand back a file's first reading after it was written again (a test's
// render, a screenshot, a golden made anew).
bool readImage(const char* path, texmap::Image* image, std::string* error) {
    useOneThread();
    auto file = OIIO::ImageInput::open(path);
    if (!file) {
        *error = "cannot read image: " + OIIO::geterror();
        return false;
    }
    const OIIO::ImageSpec spec = file->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) {
        *error = "image has no pixels";
        return false;
    }
    image->width = spec.width, image->height = spec.height, image->channels = spec.nchannels;
    image->isFloat = isFloatType(spec.format);
    image->pixels.assign(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels), 0.0f);
    // The whole file through the decoder now, so a corrupt file is reported
    // here and not as garbage pixels later.
    if (!file->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image->pixels.data()) || file->has_error()) {
        *error = "cannot read image: " + file->geterror();
        return false;
    }
    file->close();
    // 16-bit files come in as 8 bits: the framework's integer images are 8-bit.
    if (!image->isFloat && spec.format.basetype != OIIO::TypeDesc::UINT8)
        for (float& v : image->pixels) v = texmap::unorm8ToFloat(texmap::floatToUnorm8(v));
    return true;
}

bool writeImage(const texmap::Image* image, const char* path, const char* temp, std::string* error) {
    useOneThread();
    std::string extension = std::filesystem::path(path).extension().string();
    // OpenImageIO picks the writer from the extension; say plainly when it
    // has none, or when the format cannot hold this image's channels.
    auto writer = OIIO::ImageOutput::create(path);
    if (!writer) {
        OIIO::geterror();  // clear it
        *error = "cannot write image: OpenImageIO has no writer for '" + extension +
                 "' files (use .png, .exr, .tif or .jpg)";
        return false;
    }
    if (!writer->supports("alpha") && image->channels == 4 && extension == ".pfm") {
        *error = "cannot write image: PFM holds 1 or 3 channels, not RGBA (use .exr for float RGBA)";
        return false;
    }
    OIIO::ImageSpec spec(image->width, image->height, image->channels,
                         image->isFloat ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
    OIIO::ImageBuf buffer(spec);
    buffer.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, image->pixels.data());
    if (!buffer.write(temp)) {
        std::string why = buffer.geterror();
        *error = "cannot write image: " + (why.empty() ? "the " + extension + " writer refused this " +
                                                             std::to_string(image->channels) + "-channel image"
                                                       : why);
        return false;
    }
    return true;
}

const texmap::ImageModule kModule = {texmap::kImageModuleVersion, readImage, writeImage};

}  // namespace

extern "C" const texmap::ImageModule* texmapImageModule() {
    return &kModule;
}
