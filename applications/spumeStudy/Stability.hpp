#pragma once
// The stability map: one or two parameters swept over a range for each level
// of a series parameter (a method, say), each run classed as bounded (it
// completed and the studyDict's `bounded` criteria hold), stopped (the run
// stopped with a message: a stability guard, a divergence) or diverged (it
// completed out of bounds, or crashed). Along x, the first change of class
// between grid points is refined by bisection until the bracket is no wider
// than x's tolerance (in x's units, on a log axis too). Runs go to study/stability/<series level>/, resumable as the
// study's variants are.
#include <string>
#include <vector>

#include "Report.hpp"
#include "Runs.hpp"
#include "Study.hpp"

namespace Spume::study {

struct StabilityPoint {
  std::string series;  // the series level ("" without a series)
  double x = 0, y = notAvailable;
  std::string state;  // bounded | stopped | diverged | failed | interrupted
  Row row;
};

// The class of one run of the sweep.
std::string stabilityState(const Row& row);

struct StabilityLine {
  std::string series;
  double y = notAvailable;
  // The bracket of the boundary along x after bisection: the bounded end and
  // the unbounded one (the first change of class along x; with none in the
  // range, the bounded or unbounded end of the range).
  double bounded = notAvailable, unbounded = notAvailable;
  double largestStableDt = notAvailable;  // the largest median dt of a bounded run on the line
};

// Runs the sweep (unless interrupted) and writes study/stability.csv,
// stability.md and one PNG map per series level (or one without a series).
std::vector<StabilityLine> runStability(const Study& s, Executor& executor, const fs::path& studyDir);

}  // namespace Spume::study
