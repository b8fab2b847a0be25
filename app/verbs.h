// verbs.h: how the texmap program's verbs are wired. Each file in app/ adds
// its verbs to the CLI11 app; main() only dispatches.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <vector>

namespace texmap {

// A verb's body, run after parsing; returns the exit status.
using VerbAction = std::function<int()>;
struct Verbs {
    std::vector<std::pair<CLI::App*, VerbAction>> actions;
    void add(CLI::App* verb, VerbAction action) { actions.emplace_back(verb, std::move(action)); }
};

void addFrameworkVerbs(CLI::App& app, Verbs& verbs);  // run, demo, info, render, bench-context
void addGraderVerbs(CLI::App& app,
                    Verbs& verbs);  // grade, grade-all, goldens, export-student, compare, tasks, new-lab, mutants
void addBenchVerbs(CLI::App& app, Verbs& verbs);        // bench-grade, bench-frames
void addMethodBenchVerbs(CLI::App& app, Verbs& verbs);  // bench (instructor's repository only)

}  // namespace texmap
