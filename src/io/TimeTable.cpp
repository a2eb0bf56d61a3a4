#include "io/TimeTable.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "dictionary/Dictionary.hpp"

namespace Spume {

TimeTable TimeTable::read(const std::filesystem::path& path, int values, const std::string& what, const Entry& where) {
  TimeTable table;
  std::ifstream in(path);
  if (!in) throw FatalIOError(what + ": cannot open '" + path.string() + "'", where);
  const int columns = values + 1;
  std::string line;
  for (int no = 1; std::getline(in, line); ++no) {
    line = line.substr(0, line.find('#'));
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream s(line);
    double v[4] = {0, 0, 0, 0};
    int k = 0;
    while (k < columns && s >> v[k]) ++k;
    std::string rest;
    if (k < columns || (s >> rest))
      throw FatalIOError(what + ": expected " + std::to_string(columns) + " numbers (t and " + std::to_string(values) +
                             " value" + (values > 1 ? "s" : "") + "), found '" + line + "'",
                         path.string(), no);
    for (int q = 0; q < columns; ++q)
      if (!std::isfinite(v[q])) throw FatalIOError(what + ": '" + line + "' is not finite", path.string(), no);
    if (!table.t_.empty() && !(v[0] > table.t_.back()))
      throw FatalIOError(
          what + ": times must increase; " + std::to_string(v[0]) + " follows " + std::to_string(table.t_.back()),
          path.string(), no);
    table.t_.push_back(v[0]);
    table.v_.emplace_back(v[1], v[2], v[3]);
  }
  if (table.t_.empty()) throw FatalIOError(what + ": '" + path.string() + "' holds no row", where);
  return table;
}

long TimeTable::interval(scalar t) const {
  return static_cast<long>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
}

Vec3 TimeTable::value(scalar t) const {
  const long k = interval(t);
  if (k < 0) return v_.front();
  if (k + 1 >= static_cast<long>(t_.size())) return v_.back();
  const scalar a = (t - t_[k]) / (t_[k + 1] - t_[k]);
  return (1 - a) * v_[k] + a * v_[k + 1];
}

Vec3 TimeTable::slope(scalar t) const {
  const long k = interval(t);
  if (k < 0 || k + 1 >= static_cast<long>(t_.size())) return Vec3::Zero();
  return (v_[k + 1] - v_[k]) / (t_[k + 1] - t_[k]);
}

// From the first row's time (negative before it).
Vec3 TimeTable::integralFromStart(scalar t) const {
  if (t <= t_.front()) return (t - t_.front()) * v_.front();
  Vec3 sum = Vec3::Zero();
  for (std::size_t k = 0; k + 1 < t_.size(); ++k) {
    const scalar b = std::min(t, t_[k + 1]);
    sum += 0.5 * (b - t_[k]) * (v_[k] + value(b));
    if (t <= t_[k + 1]) return sum;
  }
  return sum + (t - t_.back()) * v_.back();
}

Vec3 TimeTable::integral(scalar a, scalar b) const { return integralFromStart(b) - integralFromStart(a); }

void TimeTable::subtract(const Vec3& v) {
  for (auto& x : v_) x -= v;
}

}  // namespace Spume
