#pragma once
// A study: the variants of a case that system/studyDict asks for, the
// metrics read from each run, the plots, and an optional stability sweep.
// readStudy checks the whole dictionary against the base case before anything
// runs, so a malformed studyDict stops with its file and line and no run is
// started.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "Series.hpp"

namespace Spume::study {

namespace fs = std::filesystem;

// One entry to set in a copy of the case. `path` is <file>/<entry...>, the
// file one of system/ or constant/ ("controlDict/endTime",
// "schemes/sourceTerm/type"), or written out ("constant/physicalProperties/c0").
struct Setting {
  std::string path, value;
  std::string where;  // "file, line N" of the studyDict entry, for messages
};

// One value of a parameter: a name, what it sets, and, for a list of
// numbers, the number (for plots against the parameter).
struct Level {
  std::string name;
  std::vector<Setting> settings;
  std::optional<fs::path> baseCase;  // a named set may run another case
  double number = notAvailable;
};

struct Parameter {
  std::string name;
  bool list = false;  // `entry` and `values`: one entry swept (it must exist in the case)
  std::vector<Level> levels;
};

struct Variant {
  std::string name;                          // directory under study/
  std::map<std::string, std::string> level;  // parameter -> level name
  std::map<std::string, double> number;      // parameter -> level number (NaN if named)
  std::vector<Setting> settings;             // the study's common ones, then each parameter's
  fs::path baseCase;
};

struct Metric {
  std::string name, type;  // timeSeries | final | noise | statistic
  std::string file, x = "1", y = "2";
  fs::path reference;  // timeSeries
  std::string referenceX = "1", referenceY = "2";
  Norm norm = Norm::max;
  bool relative = false;
  double lo = -1e300, hi = 1e300;  // window in x
  double shift = 0;                // timeSeries: the largest |shift|
  double value = notAvailable;     // final, statistic: the answer (a statistic: of its reference)
  std::string op = "last";         // statistic
  double average = 0;              // noise: the moving-average width; statistic: smoothing first
  double scale = 1;                // every figure is divided by it
  double xScale = 1;               // x of the run's series is multiplied by it
  double yScale = 1;               // y of the run's series is multiplied by it (before any comparison)
  double level = 0;                // statistic firstAbove: the level
};

// A run counts as bounded if it completed and every bound holds.
struct Bound {
  std::string metric;
  double min = -1e300, max = 1e300;
  std::string where;
};

struct Plot {
  std::string name, x, y, series;
  std::string xLabel, yLabel;  // default: the column's own words
  bool logX = false, logY = false, pareto = false, fitOrder = false;
};

struct StabilityAxis {
  std::string name, entry;
  std::string where;  // of the entry keyword, for messages
  double lo = 0, hi = 0, tolerance = 0;
  double factor = 1;  // the entry is set to factor x the axis value (an axis of c0/u_max sets c0)
  int points = 5;
  bool log = false;
  double at(int i) const;  // grid point i of points
};

struct Stability {
  std::string series;               // a parameter of the study (one map per level), or empty
  std::vector<StabilityAxis> axes;  // x (refined by bisection), optional y
};

struct Study {
  fs::path caseDir;  // holds system/studyDict; study/ is made here
  fs::path dictFile;
  std::vector<Setting> common;
  std::vector<Parameter> parameters;
  std::vector<Metric> metrics;
  std::vector<Bound> bounds;
  std::vector<Plot> plots;
  std::optional<Stability> stability;
  int threads = 0;   // in all (0: the machine's cores)
  int parallel = 1;  // runs at once
  fs::path baseCase;
};

Study readStudy(const fs::path& caseDir);

// The product of the parameters' levels, in order (the last varies fastest).
std::vector<Variant> variants(const Study& s);

// Adds a parameter's level to a variant: its name, number, settings and case.
void addLevel(Variant& v, const Parameter& p, const Level& l);

// Writes a file whole or not at all (a temporary renamed): a reader, or the
// next call after a crash, never sees half a table or result.
void writeAtomically(const fs::path& file, const std::string& text);

// A figure for a table: `precision` significant digits, empty for NaN.
std::string formatNumber(double v, int precision = 6);

// The file of a setting's path in a case, and the entry path inside it.
// FatalError (with `where`) if it names no file of the case.
std::pair<fs::path, std::string> resolveSetting(const fs::path& caseDir, const Setting& s);

// A name usable as a directory: letters, digits and ".+-", the rest '_'.
std::string safeName(const std::string& s);

// What a metric gives for one run directory (NaN if the run did not produce
// it, with `note` saying why).
struct MetricValue {
  double value = notAvailable;
  double shift = notAvailable;  // timeSeries with a shift
  std::string note;
};
MetricValue evaluate(const Metric& m, const fs::path& runDir);

// The series of a function object's file; for postProcessing/<name>/<t0>/<file>,
// the parts a resumed run wrote to the other start times joined in.
Series runSeries(const fs::path& file, const std::string& x, const std::string& y);

}  // namespace Spume::study
