// verbs.h: how the texmap program's verbs are wired. Each part of the
// project adds its own verbs to the CLI11 app; main() only dispatches.
#pragma once
#include <CLI/CLI.hpp>

#include <algorithm>
#include <functional>
#include <vector>

namespace texmap {

// A verb's body, run after parsing; returns the exit status.
using VerbAction = std::function<int()>;
struct Verbs {
    std::vector<std::pair<CLI::App*, VerbAction>> actions;
    void add(CLI::App* verb, VerbAction action) { actions.emplace_back(verb, std::move(action)); }
};

// For the benchmarks' reports.
inline double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

void addFrameworkVerbs(CLI::App& app, Verbs& verbs);  // info, render, bench-context, demo, run
void addGraderVerbs(CLI::App& app, Verbs& verbs);     // grade, grade-all, goldens, export-student, mutants
void addBenchVerbs(CLI::App& app, Verbs& verbs);      // bench-grade

}  // namespace texmap
