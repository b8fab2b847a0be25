// submission.h: reading a submission without trusting it. Only the files a
// lab expects are read, only if they are regular files (a symbolic link,
// say into solutions/, is refused), only up to a size limit, and only if
// they are text. They are copied into a private folder that the grader then
// compiles from; everything else is listed as ignored.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "framework/files.h"
#include "framework/lab.h"

namespace texmap {

struct Submission {
    std::string source;                                       // the folder as given
    std::string staging;                                      // private copy: staging/<lab>/<file>
    std::map<std::string, std::vector<std::string>> missing;  // lab -> files not found
    std::map<std::string, std::vector<std::string>> refused;  // lab -> "path why" for files found but refused
    std::vector<std::string> notes;                           // why a file was refused, for the student
    std::vector<std::string> ignored;                         // other paths in the submission (relative)
    std::string hash;                                         // of every accepted file's name and bytes
};

// Looks for each lab's student files at DIR/<lab>/<file>, DIR/labs/<lab>/<file>
// and DIR/<file>, or the same one folder down when DIR holds no lab but one
// folder inside it does. Creates the staging folder under `stagingRoot` and
// removes it again if anything fails. Names are as written in DIR: no link is
// followed or resolved.
Submission collectSubmission(const std::string& dir, const std::vector<const Lab*>& labs,
                             const std::string& stagingRoot);
void removeStaging(const Submission& submission);
// collectSubmission's work once the staging folder exists (throws; the caller cleans up).
void collectInto(Submission& sub, const std::string& dir, const std::vector<const Lab*>& labs);

}  // namespace texmap
