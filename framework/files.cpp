#include "framework/files.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "framework/error.h"

namespace texmap {

namespace fs = std::filesystem;

std::string readTextFile(const std::string& path, size_t maxBytes) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) throw Error(where(path) + "no such file");
    if (fs::file_size(path, ec) > maxBytes)
        throw Error(where(path) + "file is larger than " + std::to_string(maxBytes) + " bytes");
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    if (!in) throw Error(where(path) + "cannot read file");
    return text.str();
}

void writeFileAtomic(const std::string& path, const std::string& text) {
    fs::path target(path);
    std::error_code ec;
    if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
    fs::path temp = target.parent_path() / ("." + target.filename().string() + ".tmp" + std::to_string(getpid()));
    {
        std::ofstream out(temp, std::ios::binary);
        out << text;
        out.flush();
        if (!out) {
            fs::remove(temp, ec);
            throw Error(where(path) + "cannot write");
        }
    }
    fs::rename(temp, target, ec);
    if (ec) {
        fs::remove(temp, ec);
        throw Error(where(path) + "cannot write: " + ec.message());
    }
}

std::string studentFileProblem(const std::string& path) {
    struct stat st;
    if (lstat(path.c_str(), &st) != 0) return "does not exist";
    if (S_ISLNK(st.st_mode)) return "is a symbolic link; submit the file itself";
    if (!S_ISREG(st.st_mode)) return "is not a regular file";
    if (size_t(st.st_size) > kMaxStudentFileBytes)
        return "is " + std::to_string(st.st_size) + " bytes, over the limit of " + std::to_string(kMaxStudentFileBytes);
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    if (bytes.find('\0') != std::string::npos) return "is binary, not GLSL text";
    return "";
}

std::string hashBytes(const std::string& bytes, const std::string& seed) {
    unsigned long long h = 1469598103934665603ull;
    for (const std::string* s : {&seed, &bytes})
        for (unsigned char c : *s) h = (h ^ c) * 1099511628211ull;
    char out[17];
    std::snprintf(out, sizeof out, "%016llx", h);
    return out;
}

std::string hashFiles(const std::vector<std::string>& paths) {
    std::string all;
    for (const auto& p : paths) {
        std::ifstream in(p, std::ios::binary);
        std::string bytes((std::istreambuf_iterator<char>(in)), {});
        all += p.substr(p.find_last_of('/') + 1) + '\0' + hashBytes(bytes) + '\0';
    }
    return hashBytes(all);
}

}  // namespace texmap
