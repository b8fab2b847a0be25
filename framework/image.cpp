#include "image.h"

#include <OpenImageIO/imagebufalgo.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "error.h"

namespace texmap {

OIIO::ImageBuf loadImage(const std::string& path) {
    if (!std::filesystem::is_regular_file(path)) throw Error(where(path) + "no such image file");
    OIIO::ImageBuf image(path);
    // read() forces the whole file through the decoder now, so a corrupt file
    // is reported here and not as garbage pixels later.
    if (!image.read(0, 0, true) || image.has_error())
        throw Error(where(path) + "cannot read image: " + image.geterror());
    if (image.spec().width <= 0 || image.spec().height <= 0) throw Error(where(path) + "image has no pixels");
    return image;
}

void saveImage(const OIIO::ImageBuf& image, const std::string& path) {
    namespace fs = std::filesystem;
    fs::path target(path);
    std::error_code ec;
    if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
    // Same folder and same extension, so the rename is atomic and OIIO picks
    // the format from the name.
    fs::path temp = target.parent_path() /
                    ("." + target.stem().string() + ".tmp" + std::to_string(getpid()) + target.extension().string());
    // OIIO picks the writer from the extension; say plainly when it has
    // none, or when the format cannot hold this image's channels.
    auto writer = OIIO::ImageOutput::create(target.string());
    if (!writer) {
        OIIO::geterror();  // clear it
        throw Error(where(path) + "cannot write image: OpenImageIO has no writer for '" + target.extension().string() +
                    "' files (use .png, .exr, .tif or .jpg)");
    }
    if (!writer->supports("alpha") && image.nchannels() == 4 && target.extension() == ".pfm")
        throw Error(where(path) + "cannot write image: PFM holds 1 or 3 channels, not RGBA (use .exr for float RGBA)");
    if (!image.write(temp.string())) {
        fs::remove(temp, ec);
        std::string why = image.geterror();
        throw Error(where(path) + "cannot write image: " +
                    (why.empty() ? "the " + target.extension().string() + " writer refused this " +
                                       std::to_string(image.nchannels()) + "-channel image"
                                 : why));
    }
    fs::rename(temp, target, ec);
    if (ec) {
        fs::remove(temp, ec);
        throw Error(where(path) + "cannot write image: the path is taken or not writable");
    }
}

long countNonFinite(const OIIO::ImageBuf& image) {
    // Only half and float pixels can hold NaN or Inf; and ConstIterator<float>
    // below reads the buffer as floats, so it must be one.
    OIIO::TypeDesc type = image.spec().format;
    if (type != OIIO::TypeDesc::FLOAT) {
        if (type != OIIO::TypeDesc::HALF) return 0;
        return countNonFinite(image.copy(OIIO::TypeDesc::FLOAT));
    }
    long count = 0;
    const int channels = image.nchannels();
    for (OIIO::ImageBuf::ConstIterator<float> p(image); !p.done(); ++p) {
        for (int c = 0; c < channels; ++c)
            if (!std::isfinite(p[c])) {
                ++count;
                break;
            }
    }
    return count;
}

}  // namespace texmap
