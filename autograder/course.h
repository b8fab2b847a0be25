// course.h: the course's own settings, autograder/course.toml, the one file
// an instructor edits to decide how much the feedback gives away:
//
//   hints = "concept"      # "concept": what the outputs show and the idea (level 1)
//                          # "fix": a known mistake's fix as well (level 2)
//   fix_after_due = true   # on Gradescope, "fix" once the due date has passed
//
// A missing file is the defaults (concept, no fix after the due date).
#pragma once
#include <ctime>
#include <string>

namespace texmap {

struct Course {
    int hintLevel = 1;
    bool fixAfterDue = false;
};

// Throws Error naming file:line for a bad value or an unknown key.
Course loadCourse(const std::string& root);

// The level a submission gets: the course's, or 2 where fix_after_due is
// set and Gradescope's submission_metadata.json (at `metadataPath`, if
// given) has a due date before `now`. An unreadable file keeps the
// course's level: a hint is never shown early by mistake.
int hintLevelFor(const Course& course, const std::string& metadataPath, std::time_t now);

// Seconds since the epoch of an ISO 8601 time, "2027-01-15T23:59:00.000000-07:00"
// (a "Z" or no zone: UTC); -1 where it is not one.
std::time_t parseIsoTime(const std::string& text);

}  // namespace texmap
