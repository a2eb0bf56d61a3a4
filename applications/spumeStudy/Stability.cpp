#include "Stability.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "core/error.hpp"

namespace Spume::study {

namespace {

std::string value(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.8g", v);
  return buf;
}

std::string number(double v) { return formatNumber(v); }

// What an axis sets: "controlDict/maxCourant", or "physicalProperties/maxVelocity = 0.25 x".
std::string axisText(const StabilityAxis& a) {
  std::ostringstream ss;
  ss << a.entry;
  if (a.factor != 1) ss << " = " << a.factor << " x";
  return ss.str();
}

// An end of an axis' plotted range: its range with a margin of 6 % (of the
// span, or of the ratio on a log axis).
double padded(const StabilityAxis& a, bool upper) {
  if (a.log) return upper ? a.hi * std::pow(a.hi / a.lo, 0.06) : a.lo / std::pow(a.hi / a.lo, 0.06);
  return upper ? a.hi + 0.06 * (a.hi - a.lo) : a.lo - 0.06 * (a.hi - a.lo);
}

// A table cell " y |" when the map has a y axis.
std::string cell(const StabilityAxis* ay, double y) {
  std::string c;
  if (ay) c.append(" ").append(number(y)).append(" |");
  return c;
}

struct Line {
  std::size_t base;
  double y;
  std::vector<StabilityPoint> points;
  double lo = notAvailable, hi = notAvailable;  // the bracket: one end bounded, the other not
  bool boundedLow = true;                       // which end is bounded
  bool done = false;
};

}  // namespace

std::string stabilityState(const Row& row) {
  const std::string& s = row.result.status;
  if (s == "completed") return row.bounded ? "bounded" : "diverged";
  if (s == "stopped") return "stopped";
  if (s == "crashed") return "diverged";
  if (s == "failed") return "failed";
  return "interrupted";
}

std::vector<StabilityLine> runStability(const Study& s, Executor& executor, const fs::path& studyDir) {
  const Stability& st = *s.stability;
  const StabilityAxis& ax = st.axes[0];
  const StabilityAxis* ay = st.axes.size() > 1 ? &st.axes[1] : nullptr;

  // One base variant per series level; the other parameters at their first level.
  Variant common;
  common.baseCase = s.baseCase;
  common.settings = s.common;
  const Parameter* seriesParameter = nullptr;
  for (const auto& p : s.parameters) {
    if (p.name == st.series)
      seriesParameter = &p;
    else
      addLevel(common, p, p.levels.front());
  }
  std::vector<Variant> bases;
  std::vector<std::string> seriesNames;
  if (seriesParameter) {
    for (const auto& l : seriesParameter->levels) {
      Variant v = common;
      addLevel(v, *seriesParameter, l);
      bases.push_back(v);
      seriesNames.push_back(l.name);
    }
  } else {
    bases.push_back(common);
    seriesNames.push_back("");
  }

  std::vector<Line> lines;
  for (std::size_t b = 0; b < bases.size(); ++b) {
    if (ay)
      for (int j = 0; j < ay->points; ++j) lines.push_back({b, ay->at(j), {}});
    else
      lines.push_back({b, notAvailable, {}});
  }
  const auto request = [&](const Line& line, double x) {
    RunRequest rq;
    rq.variant = bases[line.base];
    rq.variant.settings.push_back({ax.entry, value(x * ax.factor), ax.where});
    std::string name = safeName(ax.name + "-" + value(x));
    if (ay) {
      rq.variant.settings.push_back({ay->entry, value(line.y * ay->factor), ay->where});
      name.append("_").append(safeName(ay->name + "-" + value(line.y)));
    }
    const std::string series = seriesNames[line.base].empty() ? "all" : safeName(seriesNames[line.base]);
    rq.variant.name = series + "/" + name;
    rq.dir = studyDir / "stability" / series / name;
    return rq;
  };
  const auto runBatch = [&](const std::vector<std::pair<std::size_t, double>>& todo) {
    std::vector<RunRequest> batch;
    for (const auto& [li, x] : todo) batch.push_back(request(lines[li], x));
    const auto results = executor.run(batch);
    std::vector<std::string> states;
    for (std::size_t k = 0; k < batch.size(); ++k) {
      StabilityPoint pt;
      pt.series = seriesNames[lines[todo[k].first].base];
      pt.x = todo[k].second;
      pt.y = lines[todo[k].first].y;
      pt.row = evaluateRow(s, batch[k], results[k]);
      pt.state = stabilityState(pt.row);
      states.push_back(pt.state);
      lines[todo[k].first].points.push_back(pt);
    }
    return states;
  };

  std::cout << "\nStability: " << ax.name << " over [" << ax.lo << ", " << ax.hi << "] (" << ax.points << " points"
            << (ax.tolerance > 0 ? ", refined to " + number(ax.tolerance) : std::string()) << ")";
  if (ay) std::cout << " against " << ay->name << " over [" << ay->lo << ", " << ay->hi << "] (" << ay->points << ")";
  if (seriesParameter) std::cout << ", for each " << st.series;
  std::cout << std::endl;
  std::vector<std::pair<std::size_t, double>> grid;
  for (std::size_t li = 0; li < lines.size(); ++li)
    for (int i = 0; i < ax.points; ++i) grid.push_back({li, ax.at(i)});
  runBatch(grid);

  // The first change of class along x (bounded or not) brackets the
  // boundary; bisection keeps the bracket, whichever side is bounded.
  const auto isBounded = [](const StabilityPoint& p) { return p.state == "bounded"; };
  for (auto& line : lines) {
    auto& pts = line.points;
    std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.x < b.x; });
    std::size_t j = 1;
    while (j < pts.size() && isBounded(pts[j]) == isBounded(pts[0])) ++j;
    const bool interrupted = std::any_of(pts.begin(), pts.end(), [](auto& p) { return p.state == "interrupted"; });
    if (j == pts.size() || interrupted || !(ax.tolerance > 0)) line.done = true;
    if (j < pts.size()) {
      line.lo = pts[j - 1].x;
      line.hi = pts[j].x;
      line.boundedLow = isBounded(pts[j - 1]);
    }
  }
  while (!Executor::interrupted()) {
    std::vector<std::pair<std::size_t, double>> todo;
    for (std::size_t li = 0; li < lines.size(); ++li) {
      Line& line = lines[li];
      if (line.done || line.hi - line.lo <= ax.tolerance) {
        line.done = true;
        continue;
      }
      todo.push_back({li, ax.log ? std::sqrt(line.lo * line.hi) : 0.5 * (line.lo + line.hi)});
    }
    if (todo.empty()) break;
    const auto states = runBatch(todo);
    for (std::size_t k = 0; k < todo.size(); ++k) {
      Line& line = lines[todo[k].first];
      if (states[k] == "interrupted")
        line.done = true;
      else if ((states[k] == "bounded") == line.boundedLow)
        line.lo = todo[k].second;
      else
        line.hi = todo[k].second;
    }
  }
  for (auto& line : lines)
    std::sort(line.points.begin(), line.points.end(), [](const auto& a, const auto& b) { return a.x < b.x; });

  // Results.
  std::vector<StabilityLine> out;
  std::ostringstream csv, md, dat;
  csv << "series,x,y,state,medianDt,steps,wallTime,cause\n";
  md << "# Stability of " << s.caseDir.filename().string() << "\n\n"
     << "x = " << ax.name << " (" << axisText(ax) << ")" << (ay ? ", y = " + ay->name + " (" + axisText(*ay) + ")" : "")
     << ". Bounded: the run completed";
  if (!s.bounds.empty()) {
    md << " with";
    for (std::size_t i = 0; i < s.bounds.size(); ++i) {
      const auto& b = s.bounds[i];
      md << (i ? "," : "") << " " << b.metric << " in [" << (b.min > -1e300 ? number(b.min) : "-inf") << ", "
         << (b.max < 1e300 ? number(b.max) : "inf") << "]";
    }
  }
  md << "; stopped: the run stopped with a message; diverged: it completed out of bounds or crashed.\n\n"
     << "| " << (st.series.empty() ? "case" : st.series) << " |" << (ay ? " " + ay->name + " |" : "") << " bounded "
     << ax.name << " | unbounded " << ax.name << " | largest stable dt (s) |\n|---|" << (ay ? "---|" : "")
     << "---|---|---|\n";
  for (const auto& line : lines) {
    StabilityLine sl;
    sl.series = seriesNames[line.base];
    sl.y = line.y;
    sl.bounded = line.boundedLow ? line.lo : line.hi;
    sl.unbounded = line.boundedLow ? line.hi : line.lo;
    if (line.points.size() && !std::isfinite(line.lo)) {
      // No change of class in the range: all bounded or none.
      (isBounded(line.points.front()) ? sl.bounded : sl.unbounded) =
          isBounded(line.points.front()) ? line.points.back().x : line.points.front().x;
    }
    for (const auto& pt : line.points) {
      if (pt.state == "bounded" && std::isfinite(pt.row.result.medianDt))
        sl.largestStableDt = std::isfinite(sl.largestStableDt) ? std::max(sl.largestStableDt, pt.row.result.medianDt)
                                                               : pt.row.result.medianDt;
      csv << csvField(sl.series) << "," << value(pt.x) << "," << (ay ? value(pt.y) : "") << "," << pt.state << ","
          << number(pt.row.result.medianDt) << "," << number(pt.row.result.steps) << ","
          << number(pt.row.result.wallTime) << ","
          << csvField(pt.row.result.cause.empty() ? pt.row.unbounded : pt.row.result.cause) << "\n";
    }
    md << "| " << (sl.series.empty() ? s.caseDir.filename().string() : sl.series) << " |" << cell(ay, line.y) << " "
       << (std::isfinite(sl.bounded) ? number(sl.bounded) : "none in range") << " | "
       << (std::isfinite(sl.unbounded) ? number(sl.unbounded) : "none in range") << " | " << number(sl.largestStableDt)
       << " |\n";
    out.push_back(sl);
  }
  md << "\nRuns (in study/stability/):\n\n| " << (st.series.empty() ? "case" : st.series) << " | " << ax.name << " |"
     << (ay ? " " + ay->name + " |" : "") << " state | median dt (s) | steps | cause |\n|---|---|" << (ay ? "---|" : "")
     << "---|---|---|---|\n";
  for (const auto& line : lines)
    for (const auto& pt : line.points)
      md << "| " << (pt.series.empty() ? s.caseDir.filename().string() : pt.series) << " | " << number(pt.x) << " |"
         << cell(ay, pt.y) << " " << pt.state << " | " << number(pt.row.result.medianDt) << " | "
         << number(pt.row.result.steps) << " | "
         << (pt.row.result.cause.empty() ? pt.row.unbounded : pt.row.result.cause) << " |\n";
  writeAtomically(studyDir / "stability.csv", csv.str());
  writeAtomically(studyDir / "stability.md", md.str());

  // The maps: points by state; in 2D one map per series level, in 1D one map
  // with a row per level.
  const fs::path plots = studyDir / "plots";
  fs::create_directories(plots);
  const char* states[] = {"bounded", "stopped", "diverged", "failed"};
  const char* styles[] = {"pt 7 ps 1.6 lc rgb '#2a9d3a'", "pt 9 ps 1.8 lc rgb '#e08a00'",
                          "pt 2 ps 1.8 lw 2 lc rgb '#d62728'", "pt 6 ps 1.6 lc rgb '#777777'"};
  const std::size_t maps = ay ? bases.size() : 1;
  for (std::size_t m = 0; m < maps; ++m) {
    const std::string tag = ay ? (seriesNames[m].empty() ? "all" : safeName(seriesNames[m])) : "all";
    std::ostringstream d, gp;
    for (const char* state : states) {
      d << "# " << state << "\n";
      bool any = false;
      for (const auto& line : lines) {
        if (ay && line.base != m) continue;
        for (const auto& pt : line.points) {
          if (pt.state != state) continue;
          d << std::setprecision(10) << pt.x << " " << (ay ? pt.y : static_cast<double>(line.base)) << "\n";
          any = true;
        }
      }
      if (!any) d << "nan nan\n";
      d << "\n\n";
    }
    d << "# boundary (midway between the last bounded and the first unbounded x)\n";
    for (const auto& line : lines) {
      if (ay && line.base != m) continue;
      if (std::isfinite(line.lo) && std::isfinite(line.hi))
        d << 0.5 * (line.lo + line.hi) << " " << (ay ? line.y : static_cast<double>(line.base)) << "\n";
    }
    d << "nan nan\n";
    writeAtomically(plots / ("stability_" + tag + ".dat"), d.str());
    gp << "set terminal pngcairo size 900,600 font ',11' noenhanced\nset output 'stability_" << tag << ".png'\n"
       << "set xlabel '" << ax.name << "'\nset grid\nset key outside right top\n"
       << "set title '" << s.caseDir.filename().string() << ": stability"
       << (ay && !seriesNames[m].empty() ? " of " + seriesNames[m] : "") << "'\n"
       << "set xrange [" << padded(ax, false) << ":" << padded(ax, true) << "]\n";
    // A log axis is labelled at its grid points (a decade may hold none).
    const auto tics = [](const StabilityAxis& a) {
      std::string t = "(";
      for (int i = 0; i < a.points; ++i) t += (i ? ", " : "") + number(a.at(i));
      return t + ")";
    };
    if (ax.log) gp << "set logscale x\nset xtics " << tics(ax) << "\n";
    if (ay) {
      gp << "set ylabel '" << ay->name << "'\nset yrange [" << padded(*ay, false) << ":" << padded(*ay, true) << "]\n";
      if (ay->log) gp << "set logscale y\nset ytics " << tics(*ay) << "\n";
    } else {
      gp << "set ylabel '" << (st.series.empty() ? "" : st.series) << "'\nset yrange [-0.5:" << bases.size() - 0.5
         << "]\nset ytics (";
      for (std::size_t b = 0; b < bases.size(); ++b)
        gp << (b ? ", " : "") << "'" << (seriesNames[b].empty() ? s.caseDir.filename().string() : seriesNames[b])
           << "' " << b;
      gp << ")\n";
    }
    gp << "plot ";
    for (int k = 0; k < 4; ++k)
      gp << (k ? ", \\\n     " : "") << "'stability_" << tag << ".dat' index " << k << " using 1:2 with points "
         << styles[k] << " title '" << states[k] << "'";
    gp << ", \\\n     'stability_" << tag << ".dat' index 4 using 1:2 with " << (ay ? "linespoints" : "points")
       << " lw 2 dt 2 pt 3 ps 2 lc rgb '#444444' title 'boundary'\n";
    writeAtomically(plots / ("stability_" + tag + ".gp"), gp.str());
    std::string message;
    const fs::path cwd = fs::current_path();
    fs::current_path(plots);
    const bool ok = runGnuplot(plots / ("stability_" + tag + ".gp"), message);
    fs::current_path(cwd);
    std::cout << "  " << (ok ? (plots / ("stability_" + tag + ".png")).string() : message) << "\n";
  }
  return out;
}

}  // namespace Spume::study
