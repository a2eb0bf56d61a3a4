#pragma once
// Time series of the verification programs: columns of a table file, linear
// interpolation, the median, the last value a log gives for a key.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace verification {

using Curve = std::vector<std::pair<double, double>>;

// Columns tCol and zCol of the data rows of `file` (fields separated by sep
// or spaces; rows starting with '#' or a letter skipped; rows whose zCol is
// nan skipped).
inline Curve readColumns(const std::filesystem::path& file, char sep, int tCol, int zCol) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  Curve c;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#' || !(std::isdigit(line[0]) || line[0] == '-' || line[0] == '.')) continue;
    std::replace(line.begin(), line.end(), sep, ' ');
    std::istringstream ss(line);
    std::vector<double> v;
    for (std::string w; ss >> w;) v.push_back(w == "nan" ? NAN : std::stod(w));
    if (static_cast<int>(v.size()) > std::max(tCol, zCol) && std::isfinite(v[zCol])) c.emplace_back(v[tCol], v[zCol]);
  }
  return c;
}

// c at t, linear between its points; nan outside them.
inline double interpolate(const Curve& c, double t) {
  if (c.empty() || t < c.front().first || t > c.back().first) return NAN;
  auto it = std::lower_bound(c.begin(), c.end(), std::make_pair(t, -1e300));
  if (it == c.begin()) return it->second;
  auto prev = it - 1;
  const double f = (t - prev->first) / (it->first - prev->first);
  return prev->second + f * (it->second - prev->second);
}

inline double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// The text after `prefix` on the last line of `file` that starts with it.
inline std::string lastValue(const std::filesystem::path& file, const std::string& prefix) {
  std::ifstream in(file);
  std::string value = "nan";
  for (std::string line; std::getline(in, line);)
    if (line.rfind(prefix, 0) == 0) value = line.substr(prefix.size());
  return value;
}

// The deltaT of every step a spumeRun log reports.
inline std::vector<double> stepSizes(const std::filesystem::path& log) {
  std::ifstream in(log);
  std::vector<double> dts;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("deltaT = ", 0) == 0) dts.push_back(std::stod(line.substr(9)));
  return dts;
}

}  // namespace verification
