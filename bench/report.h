// report.h: what `texmap bench` writes: a CSV per experiment, a Markdown
// summary, and plots drawn by gnuplot (error against time on log axes, one
// point per method, the Pareto front as a line; time against pixels).
#pragma once
#include <string>
#include <vector>

#include "bench/experiments.h"

namespace texmap::bench {

std::string rowsCsv(const std::vector<Row>& rows);  // with a header line
// What rowsCsv wrote; `path` names the file in an Error for a bad line.
std::vector<Row> parseRowsCsv(const std::string& csv, const std::string& path = "results");

// The lines of a CSV after its header, split at commas, each `count` fields
// long; Error "path:line: ..." for a line that is not.
class CsvLines {
  public:
    CsvLines(const std::string& csv, const std::string& path, size_t count);
    size_t size() const { return lines_.size(); }
    const std::string& text(size_t line, size_t field) const { return lines_[line].fields[field]; }
    double number(size_t line, size_t field) const;  // Error naming the file and line if it is not one

  private:
    struct Line {
        int number;
        std::vector<std::string> fields;
    };
    std::string path_;
    std::vector<Line> lines_;
};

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
