// files.h: reading, writing and hashing files, with errors that name the
// file. Writing is atomic (a temporary beside the target, then a rename), so
// a reader never sees half a file and a failed write leaves the old one.
#pragma once
#include <string>
#include <vector>

namespace texmap {

std::string readTextFile(const std::string& path, size_t maxBytes = 1 << 20);
void writeFileAtomic(const std::string& path, const std::string& text);
// FNV-1a, 64 bits, as 16 hex digits: a content key, not a secure hash.
std::string hashBytes(const std::string& bytes, const std::string& seed = "");
std::string hashFiles(const std::vector<std::string>& paths);  // names and contents

// The one set of limits on a student's file, for the window, `render` and the
// grader alike: a regular file (not a link), at most this size, text.
constexpr size_t kMaxStudentFileBytes = 256 * 1024;
// "" when `path` may be read as a student's file, else why not ("is a
// symbolic link; ..."); an absent file is "does not exist".
std::string studentFileProblem(const std::string& path);

}  // namespace texmap
