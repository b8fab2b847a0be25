#include "image.h"

#include <dlfcn.h>
#include <pthread.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <mutex>
#include <thread>

#include "error.h"
#include "image_module.h"

namespace texmap {

Image::Image(int w, int h, int c, bool f)
    : width(w), height(h), channels(c), isFloat(f), pixels(size_t(w) * size_t(h) * size_t(c), 0.0f) {}

void Image::set(int x, int y, const float* p) {
    float* q = at(x, y);
    for (int c = 0; c < channels; ++c) q[c] = isFloat ? p[c] : unorm8ToFloat(floatToUnorm8(p[c]));
}

void Image::get(int x, int y, float* p, int n) const {
    const float* q = at(x, y);
    for (int c = 0; c < n; ++c) p[c] = c < channels ? q[c] : 0.0f;
}

Image toRGBA(const Image& image) {
    const int n = image.channels;
    if (n == 4) return image;
    Image rgba(image.width, image.height, 4, image.isFloat);
    const int from[4] = {0, n >= 3 ? 1 : 0, n >= 3 ? 2 : 0, n == 4 ? 3 : (n == 2 ? 1 : -1)};
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const float* p = image.at(x, y);
            float* q = rgba.at(x, y);
            for (int c = 0; c < 4; ++c) q[c] = from[c] >= 0 ? p[from[c]] : 1.0f;
        }
    return rgba;
}

Image flipRows(const Image& image) {
    Image flipped = image;
    const size_t row = size_t(image.width) * size_t(image.channels);
    for (int y = 0; y < image.height; ++y)
        std::copy_n(image.pixels.begin() + std::ptrdiff_t(size_t(image.height - 1 - y) * row), row,
                    flipped.pixels.begin() + std::ptrdiff_t(size_t(y) * row));
    return flipped;
}

double largestDifference(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height || a.channels != b.channels)
        return std::numeric_limits<double>::infinity();
    double largest = 0;
    for (size_t i = 0; i < a.pixels.size(); ++i) {
        float p = a.pixels[i], q = b.pixels[i];
        if (std::isnan(p) || std::isnan(q)) {
            if (std::isnan(p) != std::isnan(q)) return std::numeric_limits<double>::infinity();
            continue;
        }
        if (p != q) largest = std::max(largest, std::fabs(double(p) - double(q)));
    }
    return largest;
}

long countNonFinite(const Image& image) {
    if (!image.isFloat) return 0;
    long count = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const float* p = image.at(x, y);
            for (int c = 0; c < image.channels; ++c)
                if (!std::isfinite(p[c])) {
                    ++count;
                    break;
                }
        }
    return count;
}

namespace {

std::mutex moduleMutex;
// Joined at exit, if a process ends before it asked for an image, so the
// thread is never destroyed running.
struct Loader {
    std::thread thread;
    ~Loader() {
        if (thread.joinable()) thread.join();
    }
} loader;
const ImageModule* module = nullptr;
std::string moduleError;

// The folder of the program this code was linked into (dladdr: Linux and
// macOS alike).
std::string programFolder() {
    Dl_info info{};
    if (!dladdr(reinterpret_cast<void*>(&programFolder), &info) || !info.dli_fname) return ".";
    return std::filesystem::path(info.dli_fname).parent_path().string();
}

// The module's file sits beside the program; TEXMAP_IMAGE_MODULE is where the
// build put it, for the test programs, which live in other folders.
void openModule() {
    std::string tried;
    for (std::string path : {programFolder() + "/" + TEXMAP_IMAGE_MODULE_NAME, std::string(TEXMAP_IMAGE_MODULE)}) {
        // Lazy binding: most of OpenImageIO's libraries are never called.
        void* handle = dlopen(path.c_str(), RTLD_LAZY | RTLD_LOCAL);
        if (!handle) {
            const char* why = dlerror();
            tried += "\n  " + path + ": " + (why ? why : "cannot open");
            continue;
        }
        auto entry = reinterpret_cast<const ImageModule* (*)()>(dlsym(handle, "texmapImageModule"));
        const ImageModule* m = entry ? entry() : nullptr;
        if (!m || m->version != kImageModuleVersion) {
            tried += "\n  " + path + ": not this build's image module (rebuild: ./texmap build)";
            continue;
        }
        module = m;
        return;
    }
    moduleError = "cannot open the image module, which reads and writes image files through OpenImageIO:" + tried;
}

const ImageModule& imageModule() {
    std::lock_guard<std::mutex> lock(moduleMutex);
    if (loader.thread.joinable()) loader.thread.join();
    if (!module && moduleError.empty()) openModule();
    if (!module) throw Error(moduleError);
    return *module;
}

void finishLoadingImageFiles() {
    std::lock_guard<std::mutex> lock(moduleMutex);
    if (loader.thread.joinable()) loader.thread.join();
}

}  // namespace

void startLoadingImageFiles() {
    std::lock_guard<std::mutex> lock(moduleMutex);
    if (module || loader.thread.joinable() || !moduleError.empty()) return;
    // Every fork() waits for the load first: a child copies the loader's
    // lock as it is, and one copied held would never be let go.
    static const int atFork = pthread_atfork(finishLoadingImageFiles, nullptr, nullptr);
    (void)atFork;
    loader.thread = std::thread(openModule);
}

bool imageFilesLoaded() {
    std::lock_guard<std::mutex> lock(moduleMutex);
    return module != nullptr || loader.thread.joinable();
}

Image loadImage(const std::string& path) {
    if (!std::filesystem::is_regular_file(path)) throw Error(where(path) + "no such image file");
    Image image;
    std::string error;
    if (!imageModule().read(path.c_str(), &image, &error)) throw Error(where(path) + error);
    return image;
}

void saveImage(const Image& image, const std::string& path) {
    namespace fs = std::filesystem;
    if (image.empty()) throw Error(where(path) + "cannot write image: it has no pixels");
    const ImageModule& io = imageModule();
    fs::path target(path);
    std::error_code ec;
    if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
    // Same folder and same extension, so the rename is atomic and the writer
    // is picked from the name.
    fs::path temp = target.parent_path() /
                    ("." + target.stem().string() + ".tmp" + std::to_string(getpid()) + target.extension().string());
    std::string error;
    if (!io.write(&image, target.string().c_str(), temp.string().c_str(), &error)) {
        fs::remove(temp, ec);
        throw Error(where(path) + error);
    }
    fs::rename(temp, target, ec);
    if (ec) {
        fs::remove(temp, ec);
        throw Error(where(path) + "cannot write image: the path is taken or not writable");
    }
}

}  // namespace texmap
