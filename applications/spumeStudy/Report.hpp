#pragma once
// What a study writes: study/results.csv and results.md (one row per variant:
// its levels, how it ended, its cost and its metrics) and the PNG plots the
// studyDict asks for, drawn by gnuplot from data files written beside them.
#include <string>
#include <vector>

#include "Runs.hpp"
#include "Study.hpp"

namespace Spume::study {

struct Row {
  Variant variant;
  fs::path dir;
  RunResult result;
  std::vector<MetricValue> metrics;  // in the order of Study::metrics
  bool bounded = false;
  std::string unbounded;  // why not, for a completed run
};

Row evaluateRow(const Study& s, const RunRequest& rq, const RunResult& r);

// A column of a row: a cost, a metric, or a parameter's number (its level's
// index when the levels are named). NaN if unknown.
double columnValue(const Study& s, const Row& row, const std::string& column);

// Quote a CSV field if it needs it.
std::string csvField(const std::string& s);

void writeResults(const Study& s, const std::vector<Row>& rows, const fs::path& studyDir);

// One PNG per plot (and its .dat and .gp); returns what was written, or why
// not (no gnuplot).
std::vector<std::string> writePlots(const Study& s, const std::vector<Row>& rows, const fs::path& studyDir);

// Runs gnuplot on a script; false (with a message) if it is missing or fails.
bool runGnuplot(const fs::path& script, std::string& message);

}  // namespace Spume::study
