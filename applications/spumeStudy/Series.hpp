#pragma once
// The numbers a study reads from its runs: tables of function-object output
// or reference CSV, and the figures spumeStudy makes of them (errors against a
// reference series with an optional best time shift, a noise figure, simple
// statistics). Pure functions of their input, so the tests check them on
// series with a known answer.
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace Spume::study {

constexpr double notAvailable = std::numeric_limits<double>::quiet_NaN();

// Columns of numbers. Read from a function object's .dat (whitespace, '#'
// comments, the last comment line before the data naming the columns) or a
// CSV (commas, the first line naming the columns if it is not numbers).
struct Table {
  std::string file;
  std::vector<std::string> names;            // may be empty: columns by number only
  std::vector<std::vector<double>> columns;  // columns[c][row]
  std::size_t rows() const { return columns.empty() ? 0 : columns[0].size(); }
  // A column by name, or by number counted from 1 ("2"). FatalError naming
  // the file and the columns it has.
  const std::vector<double>& column(const std::string& nameOrNumber) const;
};

// FatalError if the file cannot be read or its rows differ in length. A
// field that is not a number ("nan", "-") is NaN.
Table readTable(const std::filesystem::path& file);

struct Series {
  std::vector<double> x, y;  // x ascending (rows with a NaN x are dropped)
};
Series series(const Table& t, const std::string& x, const std::string& y);

// Linear interpolation; NaN outside [x.front(), x.back()] or next to a NaN.
double interpolate(const Series& s, double x);

enum class Norm { max, rms, l2 };
Norm normFromName(const std::string& name);  // FatalError listing the names
const char* normName(Norm n);

struct SeriesError {
  double error = notAvailable;      // at the best shift
  double shift = 0;                 // the best shift s (sim read at x - s)
  double unshifted = notAvailable;  // at s = 0
};

// The error of `sim` against the reference points of `ref` whose x lies in
// [lo, hi]: e_k = sim(x_k - s) - y_k, divided by |y_k| when `relative`.
//   max: max |e_k|;  rms: sqrt(mean e_k^2);  l2: sqrt(sum e_k^2 / sum y_k^2)
//   (l2 is relative by definition and ignores `relative`).
// With maxShift > 0 the shift s in [-maxShift, maxShift] that minimises the
// norm is found (a scan of 400 steps refined by golden section): an
// experiment's start time is often uncertain. A shift at which sim does not
// cover every reference point does not count; none that does gives NaN.
SeriesError seriesError(const Series& sim, const Series& ref, Norm norm, bool relative, double lo, double hi,
                        double maxShift);

// RMS of y about its centred moving average of width `window` (in x), over
// the points in [lo, hi] whose whole window lies inside the data. NaN if none.
double noise(const Series& s, double window, double lo, double hi);

// min, max, absMax, mean (trapezoidal, by x), first, last, slope (least
// squares) or firstAbove over [lo, hi]. NaN rows are skipped; NaN if no row is left.
// firstAbove: the first x in [lo, hi] at which y reaches `level` (linear
// between points; an impact time).
double statistic(const Series& s, const std::string& op, double lo, double hi, double level = 0);
bool isStatistic(const std::string& op);

// The centred moving average of width `window` at every point (the points
// whose window is cut by the ends average what lies inside).
Series movingAverage(const Series& s, double window);

// Least-squares slope of log y against log x over the finite positive
// points: the order of convergence when x is a resolution and y an error.
double fittedOrder(const std::vector<double>& x, const std::vector<double>& y);

// Indices of the points no other point beats in both x and y (both smaller
// is better), in ascending x.
std::vector<std::size_t> paretoFront(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace Spume::study
