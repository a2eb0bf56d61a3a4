#include "Report.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "core/error.hpp"

namespace Spume::study {

namespace {

std::string number(double v, int precision = 6) { return formatNumber(v, precision); }

// An axis label: the plot's own, or the cost column's words and unit.
std::string label(const std::string& given, const std::string& column) {
  if (!given.empty()) return given;
  static const std::vector<std::pair<std::string, std::string>> words{{"wallTime", "wall time (s)"},
                                                                      {"steps", "time steps"},
                                                                      {"medianDt", "median time step (s)"},
                                                                      {"msPerStep", "time per step (ms)"},
                                                                      {"particles", "particles"},
                                                                      {"maxRssMB", "peak memory (MB)"},
                                                                      {"threads", "threads"},
                                                                      {"load", "load average"}};
  for (const auto& [c, w] : words)
    if (c == column) return w;
  return column;
}

// Single quotes end a gnuplot string.
std::string gnuplotText(std::string s) {
  std::replace(s.begin(), s.end(), '\'', '"');
  return s;
}

std::string shortened(const std::string& s, std::size_t n) { return s.size() <= n ? s : s.substr(0, n - 3) + "..."; }

const Parameter* parameter(const Study& s, const std::string& name) {
  for (const auto& p : s.parameters)
    if (p.name == name) return &p;
  return nullptr;
}

}  // namespace

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return q + "\"";
}

Row evaluateRow(const Study& s, const RunRequest& rq, const RunResult& r) {
  Row row;
  row.variant = rq.variant;
  row.dir = rq.dir;
  row.result = r;
  for (const auto& m : s.metrics) row.metrics.push_back(evaluate(m, rq.dir));
  row.bounded = r.status == "completed";
  for (const auto& b : s.bounds) {
    if (!row.bounded) break;
    const double v = columnValue(s, row, b.metric);
    if (!(v >= b.min && v <= b.max)) {
      row.bounded = false;
      std::ostringstream why;
      why << b.metric << " = " << v;
      if (b.min > -1e300 && b.max < 1e300)
        why << " outside [" << b.min << ", " << b.max << "]";
      else if (b.max < 1e300)
        why << " above " << b.max;
      else
        why << " below " << b.min;
      row.unbounded = why.str();
    }
  }
  return row;
}

double columnValue(const Study& s, const Row& row, const std::string& column) {
  for (std::size_t i = 0; i < s.metrics.size(); ++i)
    if (s.metrics[i].name == column) return row.metrics[i].value;
  if (const Parameter* p = parameter(s, column)) {
    const auto it = row.variant.number.find(column);
    if (it != row.variant.number.end() && std::isfinite(it->second)) return it->second;
    const auto lv = row.variant.level.find(column);
    for (std::size_t k = 0; lv != row.variant.level.end() && k < p->levels.size(); ++k)
      if (p->levels[k].name == lv->second) return static_cast<double>(k);
    return notAvailable;
  }
  return row.result.cost(column);
}

void writeResults(const Study& s, const std::vector<Row>& rows, const fs::path& dir) {
  std::ostringstream csv, md;
  csv << "variant";
  for (const auto& p : s.parameters) csv << "," << p.name;
  csv << ",status,bounded";
  for (const auto& c : costColumns()) csv << "," << c.name;
  for (const auto& m : s.metrics) {
    csv << "," << m.name;
    if (m.shift > 0) csv << "," << m.name << "Shift";
  }
  csv << ",cause\n";
  md << "| variant |";
  for (const auto& p : s.parameters) md << " " << p.name << " |";
  md << " status | particles | steps | median dt (s) | time/step (ms) | wall (s) | peak memory (MB) | threads |";
  for (const auto& m : s.metrics) md << " " << m.name << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < s.parameters.size() + 7 + s.metrics.size() + 1; ++i) md << "---|";
  md << "\n";
  std::vector<std::string> notes;
  for (const auto& r : rows) {
    const RunResult& q = r.result;
    csv << csvField(r.variant.name);
    md << "| " << r.variant.name << " |";
    for (const auto& p : s.parameters) {
      const auto it = r.variant.level.find(p.name);
      const auto num = r.variant.number.find(p.name);
      const std::string v = it == r.variant.level.end() ? "" : it->second;
      // A list level is written as its number, a named one by its name.
      const bool numeric = num != r.variant.number.end() && std::isfinite(num->second) && v.rfind(p.name + "-", 0) == 0;
      csv << "," << csvField(numeric ? number(num->second, 10) : v);
      md << " " << (numeric ? number(num->second) : v) << " |";
    }
    const std::string cause = q.cause.empty() ? r.unbounded : q.cause;
    csv << "," << q.status << "," << (r.bounded ? 1 : 0);
    for (const auto& c : costColumns()) csv << "," << number(q.*c.value, 8);
    std::string status = q.status;
    if (q.status == "completed" && !s.bounds.empty() && !r.bounded) status = "unbounded";
    if (!cause.empty()) {
      notes.push_back(r.variant.name + ": " + status + ": " + cause);
      status += " [" + std::to_string(notes.size()) + "]";
    }
    md << " " << status << " | " << number(q.particles) << " | " << number(q.steps) << " | " << number(q.medianDt, 3)
       << " | " << number(q.msPerStep, 3) << " | " << number(q.wallTime, 3) << " | " << number(q.maxRssMB, 3) << " | "
       << number(q.threads) << " |";
    for (std::size_t i = 0; i < s.metrics.size(); ++i) {
      const auto& mv = r.metrics[i];
      csv << "," << number(mv.value, 8);
      if (s.metrics[i].shift > 0) csv << "," << number(mv.shift, 6);
      md << " " << number(mv.value, 4);
      if (s.metrics[i].shift > 0 && std::isfinite(mv.shift)) md << " (shift " << number(mv.shift, 3) << ")";
      md << " |";
    }
    csv << "," << csvField(cause) << "\n";
    md << "\n";
  }
  std::ostringstream head;
  head << "# Study " << s.caseDir.filename().string() << "\n\n"
       << rows.size() << " variants of " << s.baseCase.string() << ".\n";
  if (!s.metrics.empty()) {
    head << "\nMetrics:\n";
    for (const auto& m : s.metrics) {
      head << "- " << m.name << ": " << m.type << " of " << m.file << " (" << m.y << " against " << m.x << ")";
      if (m.type == "timeSeries")
        head << ", " << normName(m.norm) << (m.relative ? " relative" : "") << " error against "
             << m.reference.filename().string() << (m.shift > 0 ? ", best shift |s| <= " + number(m.shift) : "");
      if (m.type == "final") head << ", error against " << number(m.value) << (m.relative ? " (relative)" : "");
      if (m.type == "noise") head << ", RMS about a moving average of width " << number(m.average);
      if (m.type == "statistic") {
        head << ", " << m.op;
        if (m.op == "firstAbove") head << " " << number(m.level);
        if (m.average > 0) head << " of the moving average of width " << number(m.average);
        if (!m.reference.empty())
          head << ", error against the same of " << m.reference.filename().string() << " (" << number(m.value) << ")";
        else if (!std::isnan(m.value))
          head << ", error against " << number(m.value);
        if (!std::isnan(m.value) && m.relative) head << " (relative)";
      }
      if (m.lo > -1e300 || m.hi < 1e300) head << ", over [" << number(m.lo) << ", " << number(m.hi) << "]";
      if (m.xScale != 1 || m.yScale != 1)
        head << ", the run's x times " << number(m.xScale) << " and y times " << number(m.yScale);
      if (m.scale != 1) head << ", divided by " << number(m.scale);
      head << "\n";
    }
  }
  head << "\n";
  std::string notesText;
  if (!notes.empty()) {
    notesText = "\n";
    for (std::size_t i = 0; i < notes.size(); ++i) notesText += "[" + std::to_string(i + 1) + "] " + notes[i] + "\n";
  }
  writeAtomically(dir / "results.csv", csv.str());
  writeAtomically(dir / "results.md", head.str() + md.str() + notesText);
}

bool runGnuplot(const fs::path& script, std::string& message) {
  const pid_t pid = fork();
  if (pid < 0) {
    message = "cannot fork gnuplot";
    return false;
  }
  if (pid == 0) {
    const fs::path log = script.string() + ".log";
    FILE* f = std::freopen(log.c_str(), "w", stderr);
    (void)f;
    execlp("gnuplot", "gnuplot", script.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
    message =
        "gnuplot not found (Debian package gnuplot-nox): the data and script are in " + script.parent_path().string();
    return false;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    message = "gnuplot failed on " + script.string() + ": see " + script.string() + ".log";
    return false;
  }
  return true;
}

std::vector<std::string> writePlots(const Study& s, const std::vector<Row>& rows, const fs::path& studyDir) {
  std::vector<std::string> out;
  if (s.plots.empty()) return out;
  const fs::path dir = studyDir / "plots";
  fs::create_directories(dir);
  for (const auto& p : s.plots) {
    // Series: the levels of the series parameter, in their order.
    std::vector<std::string> seriesNames{""};
    if (const Parameter* sp = parameter(s, p.series)) {
      seriesNames.clear();
      for (const auto& l : sp->levels) seriesNames.push_back(l.name);
    }
    std::ostringstream dat, plot;
    std::vector<double> allX, allY;
    std::vector<std::string> allNames, missing;
    int block = 0;
    for (const auto& sn : seriesNames) {
      std::vector<double> xs, ys;
      std::vector<std::string> labels;
      for (const auto& r : rows) {
        if (!sn.empty() && r.variant.level.at(p.series) != sn) continue;
        const double x = columnValue(s, r, p.x), y = columnValue(s, r, p.y);
        const bool ok = std::isfinite(x) && std::isfinite(y) && (!p.logX || x > 0) && (!p.logY || y > 0);
        if (!ok) {
          missing.push_back(r.variant.name + " (" + r.result.status + ")");
          continue;
        }
        xs.push_back(x);
        ys.push_back(y);
        // A point is labelled with its levels other than the series' (a20).
        std::string label;
        for (const auto& [param, level] : r.variant.level)
          if (param != p.series && param != p.x) {
            if (!label.empty()) label += ' ';
            label += level;
          }
        labels.push_back(gnuplotText(label));
        allX.push_back(x);
        allY.push_back(y);
        allNames.push_back(r.variant.name);
      }
      if (xs.empty()) continue;
      std::vector<std::size_t> order(xs.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::sort(order.begin(), order.end(), [&](auto a, auto b) { return xs[a] < xs[b]; });
      dat << "# " << (sn.empty() ? "all" : sn) << "\n";
      for (auto i : order) dat << std::setprecision(10) << xs[i] << " " << ys[i] << " \"" << labels[i] << "\"\n";
      dat << "\n\n";
      std::string title = sn.empty() ? p.y : sn;
      if (p.fitOrder) {
        const double order = fittedOrder(xs, ys);
        if (std::isfinite(order)) title += " (order " + number(order, 3) + ")";
      }
      plot << (block ? ", \\\n     " : "plot ") << "'" << p.name << ".dat' index " << block
           << " using 1:2 with linespoints lt " << block + 1 << " lw 2 pt 7 ps 1.3 title '" << title << "', \\\n     '"
           << p.name << ".dat' index " << block << " using 1:2:3 with labels tc lt " << block + 1
           << " offset char 0, char 1 notitle";
      ++block;
    }
    if (block == 0) {
      out.push_back(p.name + ": nothing to plot (no run has both " + p.x + " and " + p.y + ")");
      continue;
    }
    if (p.pareto) {
      const auto front = paretoFront(allX, allY);
      dat << "# Pareto front\n";
      for (auto i : front) dat << std::setprecision(10) << allX[i] << " " << allY[i] << "\n";
      dat << "\n\n";
      plot << ", \\\n     '" << p.name << ".dat' index " << block
           << " using 1:2 with linespoints lw 2 dt 2 pt 6 ps 3 lc rgb '#444444' title 'Pareto front'";
    }
    std::ostringstream gp;
    gp << "# spumeStudy: " << p.y << " against " << p.x << " (gnuplot " << p.name << ".gp in this folder)\n"
       << "set terminal pngcairo size 900,600 font ',11' noenhanced\n"
       << "set output '" << p.name << ".png'\n"
       << "set xlabel '" << gnuplotText(label(p.xLabel, p.x)) << "'\nset ylabel '" << gnuplotText(label(p.yLabel, p.y))
       << "'\nset grid\nset key top right\n"
       << "set title '" << s.caseDir.filename().string() << ": " << p.y << " against " << p.x << "'\n"
       << "set autoscale fix\nset offsets graph 0.05, graph 0.05, graph 0.1, graph 0.1\n";
    if (p.logX) gp << "set logscale x\nset format x '%g'\n";
    if (p.logY) gp << "set logscale y\nset format y '%g'\n";
    if (!missing.empty()) {
      std::string text = "not shown: ";
      for (std::size_t i = 0; i < missing.size(); ++i) text += (i ? ", " : "") + missing[i];
      gp << "set bmargin 6\nset label 1 '" << shortened(text, 160) << "' at screen 0.02, screen 0.03\n";
    }
    gp << plot.str() << "\n";
    writeAtomically(dir / (p.name + ".dat"), dat.str());
    writeAtomically(dir / (p.name + ".gp"), gp.str());
    std::string message;
    const fs::path cwd = fs::current_path();
    fs::current_path(dir);
    const bool ok = runGnuplot(dir / (p.name + ".gp"), message);
    fs::current_path(cwd);
    out.push_back(ok ? (dir / (p.name + ".png")).string() : p.name + ": " + message);
  }
  return out;
}

}  // namespace Spume::study
