// texmap: the program behind ./texmap. Verbs come from the framework and the
// autograder; every error reaches the user as one message and a non-zero exit.
#include <cstdio>

#include "app/verbs.h"
#include "framework/error.h"

int main(int argc, char** argv) {
    // Line by line also into a pipe or a log: "compiled" shows when it happens.
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    CLI::App app{"Texmap Labs: texture-mapping labs, their runner and their grader"};
    app.require_subcommand(1);
    texmap::Verbs verbs;
    texmap::addFrameworkVerbs(app, verbs);
    texmap::addGraderVerbs(app, verbs);
    texmap::addBenchVerbs(app, verbs);
    texmap::addMethodBenchVerbs(app, verbs);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    try {
        for (auto& [verb, action] : verbs.actions)
            if (verb->parsed()) return action();
    } catch (const texmap::Error& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "texmap: %s\n", e.what());
        return 1;
    }
    return 1;
}
