#include "Series.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numeric>
#include <sstream>

#include "core/error.hpp"

namespace Spume::study {

namespace {

std::vector<std::string> fields(const std::string& line, bool csv) {
  std::vector<std::string> out;
  if (csv) {
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) {
      const auto b = f.find_first_not_of(" \t\r"), e = f.find_last_not_of(" \t\r");
      out.push_back(b == std::string::npos ? std::string() : f.substr(b, e - b + 1));
    }
  } else {
    std::istringstream ss(line);
    for (std::string f; ss >> f;) out.push_back(f);
  }
  return out;
}

bool parseNumber(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end && *end == '\0';
}

}  // namespace

const std::vector<double>& Table::column(const std::string& key) const {
  for (std::size_t c = 0; c < names.size() && c < columns.size(); ++c)
    if (names[c] == key) return columns[c];
  double v = 0;
  if (parseNumber(key, v) && v >= 1 && v == std::floor(v) && v <= static_cast<double>(columns.size()))
    return columns[static_cast<std::size_t>(v) - 1];
  std::string have;
  for (const auto& n : names) have += " " + n;
  throw FatalError("no column '" + key + "' in '" + file + "': it has " + std::to_string(columns.size()) + " columns" +
                   (have.empty() ? std::string(" (unnamed: give a number from 1)") : ":" + have));
}

Table readTable(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw FatalError("cannot read '" + path.string() + "'");
  Table t;
  t.file = path.string();
  const bool csv = path.extension() == ".csv";
  std::vector<std::string> lastComment;
  int lineNo = 0;
  for (std::string line; std::getline(in, line);) {
    ++lineNo;
    const auto b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos) continue;
    if (line[b] == '#') {
      lastComment = fields(line.substr(b + 1), false);
      continue;
    }
    // A vector "(a b c)" of a function object's row is three columns; its
    // name N in the header becomes N_x N_y N_z.
    std::vector<int> groupSize;
    if (!csv && line.find('(') != std::string::npos) {
      std::string flat = line;
      int depth = 0;
      for (char& ch : flat) {
        if (ch == '(' || ch == ')') {
          depth += ch == '(' ? 1 : -1;
          ch = ' ';
        }
      }
      if (depth != 0) throw FatalError("'" + t.file + "', line " + std::to_string(lineNo) + ": unbalanced parentheses");
      std::istringstream ss(line);
      for (std::string w; ss >> w;) {
        if (w.front() == '(') {
          int n = 1;
          while (w.back() != ')' && ss >> w) ++n;
          groupSize.push_back(n);
        } else {
          groupSize.push_back(1);
        }
      }
      line = flat;
    }
    auto f = fields(line, csv);
    std::vector<double> row(f.size());
    bool numeric = true;
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (!parseNumber(f[i], row[i])) {
        const bool missing = f[i] == "nan" || f[i] == "-nan" || f[i] == "-" || f[i].empty();
        if (!missing) numeric = false;
        row[i] = notAvailable;
      }
    }
    if (!numeric) {
      if (t.columns.empty() && t.names.empty()) {
        t.names = f;  // a header line
        continue;
      }
      throw FatalError("'" + t.file + "', line " + std::to_string(lineNo) + ": '" + line + "' is not a row of numbers");
    }
    if (t.columns.empty()) {
      t.columns.resize(row.size());
      if (t.names.empty() && lastComment.size() == row.size()) t.names = lastComment;
      if (t.names.empty() && !groupSize.empty() && lastComment.size() == groupSize.size()) {
        static const char* axis[] = {"_x", "_y", "_z"};
        for (std::size_t g = 0; g < groupSize.size(); ++g)
          for (int k = 0; k < groupSize[g]; ++k)
            t.names.push_back(groupSize[g] == 1 ? lastComment[g] : lastComment[g] + (k < 3 ? axis[k] : "_"));
      }
    }
    if (row.size() != t.columns.size())
      throw FatalError("'" + t.file + "', line " + std::to_string(lineNo) + " has " + std::to_string(row.size()) +
                       " columns, the rows before it " + std::to_string(t.columns.size()));
    for (std::size_t i = 0; i < row.size(); ++i) t.columns[i].push_back(row[i]);
  }
  return t;
}

Series series(const Table& t, const std::string& x, const std::string& y) {
  const auto& cx = t.column(x);
  const auto& cy = t.column(y);
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < cx.size(); ++i)
    if (std::isfinite(cx[i])) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cx[a] < cx[b]; });
  Series s;
  for (auto i : order) {
    s.x.push_back(cx[i]);
    s.y.push_back(cy[i]);
  }
  return s;
}

double interpolate(const Series& s, double x) {
  if (s.x.empty() || !(x >= s.x.front() && x <= s.x.back())) return notAvailable;
  auto it = std::lower_bound(s.x.begin(), s.x.end(), x);
  std::size_t i = static_cast<std::size_t>(it - s.x.begin());
  if (s.x[i] == x) return s.y[i];
  const double w = (x - s.x[i - 1]) / (s.x[i] - s.x[i - 1]);
  return (1 - w) * s.y[i - 1] + w * s.y[i];
}

Norm normFromName(const std::string& name) {
  if (name == "max") return Norm::max;
  if (name == "rms") return Norm::rms;
  if (name == "l2") return Norm::l2;
  throw FatalError("unknown norm '" + name + "': max, rms or l2");
}

const char* normName(Norm n) { return n == Norm::max ? "max" : n == Norm::rms ? "rms" : "l2"; }

namespace {

double errorAt(const Series& sim, const Series& ref, Norm norm, bool relative, double lo, double hi, double s) {
  double sum = 0, sumRef = 0, worst = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < ref.x.size(); ++k) {
    if (ref.x[k] < lo || ref.x[k] > hi || !std::isfinite(ref.y[k])) continue;
    const double v = interpolate(sim, ref.x[k] - s);
    if (!std::isfinite(v)) return notAvailable;
    double e = v - ref.y[k];
    if (relative && norm != Norm::l2) e /= std::abs(ref.y[k]);
    worst = std::max(worst, std::abs(e));
    sum += e * e;
    sumRef += ref.y[k] * ref.y[k];
    ++n;
  }
  if (n == 0) return notAvailable;
  switch (norm) {
    case Norm::max:
      return worst;
    case Norm::rms:
      return std::sqrt(sum / static_cast<double>(n));
    case Norm::l2:
      return sumRef > 0 ? std::sqrt(sum / sumRef) : notAvailable;
  }
  return notAvailable;
}

}  // namespace

SeriesError seriesError(const Series& sim, const Series& ref, Norm norm, bool relative, double lo, double hi,
                        double maxShift) {
  SeriesError r;
  r.unshifted = errorAt(sim, ref, norm, relative, lo, hi, 0);
  r.error = r.unshifted;
  if (!(maxShift > 0)) return r;
  const auto f = [&](double s) {
    const double e = errorAt(sim, ref, norm, relative, lo, hi, s);
    return std::isfinite(e) ? e : std::numeric_limits<double>::infinity();
  };
  constexpr int steps = 400;
  const double h = 2 * maxShift / steps;
  double best = std::numeric_limits<double>::infinity(), bestS = 0;
  for (int i = 0; i <= steps; ++i) {
    const double s = -maxShift + i * h;
    const double e = f(s);
    // Ties go to the smallest |s|: an exact answer needs no shift.
    if (e < best || (e == best && std::abs(s) < std::abs(bestS))) {
      best = e;
      bestS = s;
    }
  }
  if (!std::isfinite(best)) {
    r.error = notAvailable;
    return r;
  }
  // Golden section within one scan step either side (the norm of a
  // piecewise-linear interpolant is piecewise smooth: the scan finds the basin).
  double a = std::max(-maxShift, bestS - h), b = std::min(maxShift, bestS + h);
  const double g = (std::sqrt(5.0) - 1) / 2;
  double c = b - g * (b - a), d = a + g * (b - a), fc = f(c), fd = f(d);
  for (int it = 0; it < 60 && b - a > 1e-12 * std::max(1.0, maxShift); ++it) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - g * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + g * (b - a);
      fd = f(d);
    }
  }
  const double sRefined = (a + b) / 2, eRefined = f(sRefined);
  if (eRefined < best) {
    best = eRefined;
    bestS = sRefined;
  }
  r.error = best;
  r.shift = bestS;
  return r;
}

double noise(const Series& s, double window, double lo, double hi) {
  const std::size_t n = s.x.size();
  if (n == 0 || !(window > 0)) return notAvailable;
  double sum = 0;
  std::size_t count = 0;
  std::size_t a = 0, b = 0;  // the window [a, b) of point i
  double windowSum = 0;
  std::size_t windowFinite = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double from = s.x[i] - window / 2, to = s.x[i] + window / 2;
    while (b < n && s.x[b] <= to) {
      if (std::isfinite(s.y[b])) windowSum += s.y[b], ++windowFinite;
      ++b;
    }
    while (a < b && s.x[a] < from) {
      if (std::isfinite(s.y[a])) windowSum -= s.y[a], --windowFinite;
      ++a;
    }
    if (s.x[i] < lo || s.x[i] > hi || from < s.x.front() || to > s.x.back()) continue;
    if (!std::isfinite(s.y[i]) || windowFinite == 0) continue;
    const double d = s.y[i] - windowSum / static_cast<double>(windowFinite);
    sum += d * d;
    ++count;
  }
  return count ? std::sqrt(sum / static_cast<double>(count)) : notAvailable;
}

bool isStatistic(const std::string& op) {
  return op == "min" || op == "max" || op == "absMax" || op == "mean" || op == "first" || op == "last" ||
         op == "slope" || op == "firstAbove";
}

Series movingAverage(const Series& s, double window) {
  Series out = s;
  const std::size_t n = s.x.size();
  std::size_t a = 0, b = 0, finite = 0;
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (b < n && s.x[b] <= s.x[i] + window / 2) {
      if (std::isfinite(s.y[b])) sum += s.y[b], ++finite;
      ++b;
    }
    while (a < b && s.x[a] < s.x[i] - window / 2) {
      if (std::isfinite(s.y[a])) sum -= s.y[a], --finite;
      ++a;
    }
    out.y[i] = finite ? sum / static_cast<double>(finite) : notAvailable;
  }
  return out;
}

double statistic(const Series& s, const std::string& op, double lo, double hi, double level) {
  std::vector<std::size_t> in;
  for (std::size_t i = 0; i < s.x.size(); ++i)
    if (s.x[i] >= lo && s.x[i] <= hi) in.push_back(i);
  if (in.empty()) return notAvailable;
  if (op == "firstAbove") {
    for (std::size_t k = 0; k < in.size(); ++k) {
      const std::size_t i = in[k];
      if (!(s.y[i] >= level)) continue;
      if (k == 0 || !std::isfinite(s.y[in[k - 1]])) return s.x[i];
      const std::size_t j = in[k - 1];
      return s.x[j] + (level - s.y[j]) / (s.y[i] - s.y[j]) * (s.x[i] - s.x[j]);
    }
    return notAvailable;
  }
  if (op == "slope") {
    // Least squares over the finite points.
    double sx = 0, sy = 0, sxx = 0, sxy = 0, n = 0;
    for (auto i : in) {
      if (!std::isfinite(s.y[i])) continue;
      sx += s.x[i];
      sy += s.y[i];
      sxx += s.x[i] * s.x[i];
      sxy += s.x[i] * s.y[i];
      ++n;
    }
    const double den = n * sxx - sx * sx;
    return n >= 2 && den > 0 ? (n * sxy - sx * sy) / den : notAvailable;
  }
  if (op == "first") return s.y[in.front()];
  if (op == "last") return s.y[in.back()];
  if (op == "mean") {
    if (in.size() == 1) return s.y[in[0]];
    double area = 0;
    for (std::size_t k = 1; k < in.size(); ++k)
      area += 0.5 * (s.y[in[k]] + s.y[in[k - 1]]) * (s.x[in[k]] - s.x[in[k - 1]]);
    const double span = s.x[in.back()] - s.x[in.front()];
    return span > 0 ? area / span : s.y[in.back()];
  }
  double best = op == "min" ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  for (auto i : in) {
    // A NaN row (no particle in a sensor's reach) is no value; if every row
    // is NaN the answer is NaN.
    if (!std::isfinite(s.y[i])) {
      if (std::isnan(s.y[i])) continue;
      return s.y[i] > 0 || op == "absMax" ? std::numeric_limits<double>::infinity()
                                          : -std::numeric_limits<double>::infinity();
    }
    const double v = op == "absMax" ? std::abs(s.y[i]) : s.y[i];
    best = op == "min" ? std::min(best, v) : std::max(best, v);
  }
  return std::isfinite(best) ? best : notAvailable;
}

double fittedOrder(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if (!(x[i] > 0 && y[i] > 0 && std::isfinite(x[i]) && std::isfinite(y[i]))) continue;
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
    ++n;
  }
  if (n < 2) return notAvailable;
  const double dn = static_cast<double>(n), den = dn * sxx - sx * sx;
  return den > 0 ? (dn * sxy - sx * sy) / den : notAvailable;
}

std::vector<std::size_t> paretoFront(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i])) idx.push_back(i);
  std::sort(idx.begin(), idx.end(),
            [&](std::size_t a, std::size_t b) { return x[a] < x[b] || (x[a] == x[b] && y[a] < y[b]); });
  std::vector<std::size_t> front;
  double bestY = std::numeric_limits<double>::infinity();
  for (auto i : idx) {
    if (y[i] < bestY) {
      front.push_back(i);
      bestY = y[i];
    }
  }
  return front;
}

}  // namespace Spume::study
