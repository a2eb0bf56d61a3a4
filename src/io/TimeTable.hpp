#pragma once
// A table of values against time from a text file, as boundary conditions
// and motions read them: one row per line, "t v1 [v2 v3]" ('#' starts a
// comment, blank lines are skipped), the times increasing. Between rows the
// values are linear in time; before the first row they are the first row's,
// after the last the last row's. Errors name the file and line.
#include <filesystem>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace Spume {

class Entry;

class TimeTable {
 public:
  // `values` columns after the time (1 to 3); `what` names the table in
  // messages ("inflow 'inlet': velocityTable"); `where` is the entry naming
  // the file (for a file that cannot be opened or holds no row).
  static TimeTable read(const std::filesystem::path& path, int values, const std::string& what, const Entry& where);

  std::size_t rows() const { return t_.size(); }
  const std::vector<scalar>& times() const { return t_; }
  // The values at row k (unused components 0).
  const Vec3& row(std::size_t k) const { return v_[k]; }
  // Linear between rows, held beyond them.
  Vec3 value(scalar t) const;
  // d value / dt: constant over each interval, 0 beyond the rows.
  Vec3 slope(scalar t) const;
  // The integral of value over [a, b] (exact: trapezoids, and the held
  // values beyond the rows).
  Vec3 integral(scalar a, scalar b) const;
  // Every value less v (a table read relative to its value at some time).
  void subtract(const Vec3& v);

 private:
  long interval(scalar t) const;  // k with t_k <= t < t_k+1; -1 before the first
  Vec3 integralFromStart(scalar t) const;
  std::vector<scalar> t_;
  std::vector<Vec3> v_;
};

}  // namespace Spume
