#include "verbs.h"

namespace texmap {

void addGraderVerbs(CLI::App&, Verbs&) {}

}  // namespace texmap
