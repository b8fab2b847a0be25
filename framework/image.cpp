#include "framework/image.h"

#include <dlfcn.h>
#include <unistd.h>
#ifdef __APPLE__
#include <mach-o/dyld.h>
#endif

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <limits>
#include <mutex>
#include <thread>

#include "framework/error.h"
#include "framework/image_module.h"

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
    const int from[4] = {0, n >= 3 ? 1 : 0, n >= 3 ? 2 : 0, n == 2 ? 1 : -1};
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

// The module, the error that stopped it opening, and the thread opening it,
// behind one lock. All of it lives in one object, so nothing the thread writes
// is destroyed before the thread is joined at exit.
struct Loader {
    std::mutex mutex;
    std::atomic<const ImageModule*> module{nullptr};
    std::string error;
    std::thread* thread = nullptr;  // never destroyed in a child, which does not own it
    pid_t owner = 0;                // the process whose thread it is

    // Waits for this process's own thread; a forked child forgets its
    // parent's (the forks wait for it first, finishLoadingImageFiles).
    void join() {
        if (!thread) return;
        if (owner == getpid()) {
            thread->join();
            delete thread;
        }
        thread = nullptr;
    }
    ~Loader() {
        std::lock_guard<std::mutex> lock(mutex);
        join();
    }
} loader;

#ifdef TEXMAP_IMAGE_MODULE_LINKED
// The browser build links its module (stb's) into the program: nothing to open.
void openModule() {
    loader.module = texmapImageModule();
}
#else
// The folder of the running program (the module sits beside it).
std::string programFolder() {
#ifdef __APPLE__
    char path[4096];
    uint32_t size = sizeof path;
    std::filesystem::path self = _NSGetExecutablePath(path, &size) == 0 ? std::filesystem::path(path) : "";
#else
    std::error_code ec;
    std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
#endif
    return self.parent_path().string();
}

// Beside the program first; then TEXMAP_IMAGE_MODULE, where the build put it,
// for the test programs, which live in other folders.
void openModule() {
    std::string tried;
    std::string beside = programFolder() + "/" + TEXMAP_IMAGE_MODULE_NAME, built = TEXMAP_IMAGE_MODULE;
    for (const std::string& path : beside == built ? std::vector<std::string>{built} : std::vector{beside, built}) {
        // Lazy binding: most of OpenImageIO's libraries are never called.
        void* handle = dlopen(path.c_str(), RTLD_LAZY | RTLD_LOCAL);
        if (!handle) {
            const char* why = dlerror();
            tried += "\n  " + (why ? std::string(why) : path + ": cannot open");
            continue;
        }
        auto entry = reinterpret_cast<const ImageModule* (*)()>(dlsym(handle, "texmapImageModule"));
        const ImageModule* m = entry ? entry() : nullptr;
        if (!m || m->version != kImageModuleVersion) {
            tried += "\n  " + path + ": not this build's image module (rebuild: ./texmap build)";
            continue;
        }
        loader.module = m;
        return;
    }
    loader.error = "cannot open the image module, which reads and writes image files through OpenImageIO:" + tried;
}
#endif

// For reading or writing `file`, which an error names.
const ImageModule& imageModule(const std::string& file) {
    if (const ImageModule* m = loader.module) return *m;
    std::lock_guard<std::mutex> lock(loader.mutex);
    loader.join();
    if (!loader.module && loader.error.empty()) openModule();
    if (!loader.module) throw Error(where(file) + loader.error);
    return *loader.module;
}

}  // namespace

void startLoadingImageFiles() {
    std::lock_guard<std::mutex> lock(loader.mutex);
    if (loader.module || loader.thread || !loader.error.empty()) return;
#ifdef TEXMAP_IMAGE_MODULE_LINKED
    openModule();  // nothing to wait for, and the browser build has no threads
#else
    loader.owner = getpid();
    loader.thread = new std::thread(openModule);
#endif
}

void finishLoadingImageFiles() {
    std::lock_guard<std::mutex> lock(loader.mutex);
    loader.join();
}

bool imageFilesLoaded() {
    std::lock_guard<std::mutex> lock(loader.mutex);
    return loader.module != nullptr || loader.thread;
}

Image loadImage(const std::string& path) {
    if (!std::filesystem::is_regular_file(path)) throw Error(where(path) + "no such image file");
    Image image;
    std::string error;
    if (!imageModule(path).read(path.c_str(), &image, &error)) throw Error(where(path) + error);
    return image;
}

void saveImage(const Image& image, const std::string& path) {
    namespace fs = std::filesystem;
    if (image.empty()) throw Error(where(path) + "cannot write image: it has no pixels");
    const ImageModule& io = imageModule(path);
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
