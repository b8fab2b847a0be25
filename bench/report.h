// report.h: what `texmap bench` writes: a CSV per experiment, a Markdown
// summary, and plots drawn by gnuplot (error against time on log axes, one
// point per method, the Pareto front as a line; time against pixels).
#pragma once
#include <string>
#include <vector>

#include "experiments.h"

namespace texmap::bench {

std::string rowsCsv(const std::vector<Row>& rows);      // with a header line
std::vector<Row> parseRowsCsv(const std::string& csv);  // what rowsCsv wrote

struct RunInfo {
    std::string command;  // as typed, for the summary
    int cores = 0;
    double seconds = 0;
};

std::string summaryMarkdown(const Results& results, const RunInfo& info);

// Writes DIR/filters.csv, growth.csv, backends.csv, summary.md and, with
// `plots`, DIR/plots/ (the data, plots.gp, and the SVGs gnuplot draws from
// it). Throws Error naming what failed; gnuplot missing is one of them.
void writeResults(const std::string& dir, const Results& results, const RunInfo& info, bool plots);
// DIR/plots/ alone, from the rows given.
void writePlots(const std::string& dir, const Results& results);
// The rows of DIR's CSVs, as writeResults wrote them (Error naming a
// missing or malformed file): `texmap bench --replot DIR` draws the plots
// again from them, without measuring again.
Results readResults(const std::string& dir);

}  // namespace texmap::bench
