#include "Study.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>

#include "Runs.hpp"
#include "core/error.hpp"
#include "dictionary/Dictionary.hpp"

namespace Spume::study {

namespace {

const std::set<std::string> metricTypes{"timeSeries", "final", "noise", "statistic"};

std::string where(const Entry& e) { return e.file() + ", line " + std::to_string(e.line()); }

Setting settingOf(const Entry& e) {
  if (e.isDict())
    throw FatalIOError("'" + e.keyword() + "' sets a sub-dictionary: give each entry as <file>/<path> value", e);
  e.markUsed();
  return {e.keyword(), e.valueString(), where(e)};
}

// The keywords of a dictionary as settings, `skip` excepted.
std::vector<Setting> settingsOf(const Dictionary& d, const std::set<std::string>& skip = {}) {
  std::vector<Setting> out;
  for (const auto& e : d.entries())
    if (!skip.count(e->keyword())) out.push_back(settingOf(*e));
  return out;
}

double numberOf(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  return end && *end == '\0' && !text.empty() ? v : notAvailable;
}

fs::path caseOf(const Dictionary& d, const std::string& key, const fs::path& relativeTo) {
  const Entry& e = d.lookupEntry(key);
  fs::path p = d.get<word>(key);
  if (p.is_relative()) p = relativeTo / p;
  if (!fs::is_regular_file(p / "system" / "controlDict"))
    throw FatalIOError("'" + p.string() + "' is not a case directory (no system/controlDict)", e);
  return fs::weakly_canonical(p);
}

// The [lo, hi] of a `window (lo hi)` entry.
void readWindow(const Dictionary& d, double& lo, double& hi) {
  if (!d.found("window")) return;
  const auto w = d.get<std::vector<scalar>>("window");
  if (w.size() != 2 || !(w[0] <= w[1]))
    throw FatalIOError("window needs two numbers (lo hi) with lo <= hi", d.lookupEntry("window"));
  lo = w[0];
  hi = w[1];
}

// A column: a name, or a number counted from 1.
std::string columnKey(const Dictionary& d, const std::string& key, const std::string& deflt) {
  const Entry* e = d.findEntry(key);
  if (!e) return deflt;
  e->markUsed();
  if (e->isDict() || e->tokens().size() != 1) throw FatalIOError("'" + key + "' must be a column name or number", *e);
  return e->tokens()[0].text;
}

Metric readMetric(const Dictionary& d, const std::string& name, const fs::path& studyDir) {
  Metric m;
  m.name = name;
  m.type = d.get<word>("type");
  if (!metricTypes.count(m.type))
    throw FatalIOError("unknown metric type '" + m.type + "': timeSeries, final, noise or statistic",
                       d.lookupEntry("type"));
  m.file = d.get<word>("file");
  m.x = columnKey(d, "x", "1");
  m.y = columnKey(d, "y", "2");
  m.scale = d.getOrDefault<scalar>("scale", 1.0);
  m.xScale = d.getOrDefault<scalar>("xScale", 1.0);
  m.yScale = d.getOrDefault<scalar>("yScale", 1.0);
  if (!(m.scale != 0) || !(m.xScale > 0) || !(m.yScale != 0))
    throw FatalIOError("scale and yScale must not be 0 and xScale must be positive", d);
  readWindow(d, m.lo, m.hi);
  if (m.type == "timeSeries") {
    m.reference = d.get<word>("reference");
    if (m.reference.is_relative()) m.reference = studyDir / m.reference;
    m.norm = normFromName(d.getOrDefault<word>("norm", "max"));
    m.relative = d.getOrDefault<bool>("relative", false);
    m.referenceX = columnKey(d, "referenceX", "1");
    m.referenceY = columnKey(d, "referenceY", "2");
    m.shift = d.getOrDefault<scalar>("shift", 0.0);
    if (m.shift < 0) throw FatalIOError("shift (the largest |time shift|) must be >= 0", d.lookupEntry("shift"));
    // The reference is read now: a bad file or column stops the study before any run.
    try {
      const Table t = readTable(m.reference);
      (void)series(t, m.referenceX, m.referenceY);
    } catch (const FatalIOError&) {
      throw;
    } catch (const FatalError& e) {
      throw FatalIOError(std::string("reference of metric '") + name + "': " + e.what(), d.lookupEntry("reference"));
    }
  } else if (m.type == "final") {
    m.value = d.get<scalar>("value");
    m.relative = d.getOrDefault<bool>("relative", false);
    if (m.relative && m.value == 0)
      throw FatalIOError("a relative error against 0 is undefined: relative no", d.lookupEntry("value"));
  } else if (m.type == "noise") {
    m.average = d.get<scalar>("average");
    if (!(m.average > 0))
      throw FatalIOError("average (the moving-average width) must be > 0", d.lookupEntry("average"));
  } else {
    m.op = d.get<word>("op");
    if (!isStatistic(m.op))
      throw FatalIOError("unknown op '" + m.op + "': min, max, absMax, mean, first, last, slope or firstAbove",
                         d.lookupEntry("op"));
    if (m.op == "firstAbove") m.level = d.get<scalar>("level");
    m.average = d.getOrDefault<scalar>("average", 0.0);
    if (m.average < 0) throw FatalIOError("average (a smoothing width) must be >= 0", d.lookupEntry("average"));
    // Optionally against the same statistic of a reference series, or a number.
    m.relative = d.getOrDefault<bool>("relative", false);
    if (d.found("reference")) {
      m.reference = d.get<word>("reference");
      if (m.reference.is_relative()) m.reference = studyDir / m.reference;
      m.referenceX = columnKey(d, "referenceX", "1");
      m.referenceY = columnKey(d, "referenceY", "2");
      try {
        Series ref = series(readTable(m.reference), m.referenceX, m.referenceY);
        if (m.average > 0) ref = movingAverage(ref, m.average);
        m.value = statistic(ref, m.op, m.lo, m.hi, m.level);
      } catch (const FatalError& e) {
        throw FatalIOError(std::string("reference of metric '") + name + "': " + e.what(), d.lookupEntry("reference"));
      }
      if (!std::isfinite(m.value))
        throw FatalIOError("the reference has no " + m.op + " in the window", d.lookupEntry("reference"));
    } else if (d.found("value")) {
      m.value = d.get<scalar>("value");
    }
  }
  return m;
}

bool isCostColumn(const std::string& c) {
  for (const auto& col : costColumns())
    if (col.name == c) return true;
  return false;
}

}  // namespace

std::string safeName(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '+' || c == '-') ? c : '_';
  return out.empty() ? "_" : out;
}

double StabilityAxis::at(int i) const {
  const double t = points > 1 ? static_cast<double>(i) / (points - 1) : 0;
  return log ? lo * std::pow(hi / lo, t) : lo + t * (hi - lo);
}

std::pair<fs::path, std::string> resolveSetting(const fs::path& caseDir, const Setting& s) {
  std::vector<std::string> parts;
  std::stringstream ss(s.path);
  for (std::string p; std::getline(ss, p, '/');)
    if (!p.empty()) parts.push_back(p);
  const auto rest = [&](std::size_t from) {
    std::string r;
    for (std::size_t i = from; i < parts.size(); ++i) r += (r.empty() ? "" : "/") + parts[i];
    return r;
  };
  if (parts.size() >= 3 && (parts[0] == "system" || parts[0] == "constant")) {
    const fs::path f = caseDir / parts[0] / parts[1];
    if (fs::is_regular_file(f)) return {f, rest(2)};
  } else if (parts.size() >= 2) {
    const fs::path sys = caseDir / "system" / parts[0], con = caseDir / "constant" / parts[0];
    const bool inSystem = fs::is_regular_file(sys), inConstant = fs::is_regular_file(con);
    if (inSystem && inConstant)
      throw FatalError(s.where + ": '" + s.path + "': both system/" + parts[0] + " and constant/" + parts[0] +
                       " exist in " + caseDir.string() + ": write system/" + s.path + " or constant/" + s.path);
    if (inSystem) return {sys, rest(1)};
    if (inConstant) return {con, rest(1)};
  }
  throw FatalError(s.where + ": '" + s.path + "' names no dictionary of the case " + caseDir.string() +
                   " (give <file>/<entry>, the file in system/ or constant/, e.g. controlDict/endTime)");
}

Study readStudy(const fs::path& caseDir) {
  Study s;
  s.caseDir = fs::weakly_canonical(caseDir);
  s.dictFile = s.caseDir / "system" / "studyDict";
  if (!fs::is_regular_file(s.dictFile)) throw FatalError("no study: " + s.dictFile.string() + " does not exist");
  const Dictionary d = Dictionary::fromFile(s.dictFile);
  s.baseCase = d.found("case") ? caseOf(d, "case", s.caseDir) : s.caseDir;
  if (!fs::is_regular_file(s.baseCase / "system" / "controlDict"))
    throw FatalIOError("the study's case " + s.baseCase.string() + " has no system/controlDict: name one with `case`",
                       d);
  s.threads = d.getOrDefault<label>("threads", 0);
  s.parallel = d.getOrDefault<label>("parallel", 1);
  if (s.threads < 0 || s.parallel < 1) throw FatalIOError("threads must be >= 0 (0: all cores) and parallel >= 1", d);
  if (const Dictionary* c = d.findDict("set")) s.common = settingsOf(*c);

  std::set<std::string> names;
  if (const Dictionary* ps = d.findDict("parameters")) {
    for (const auto& e : ps->entries()) {
      e->markUsed();
      if (!e->isDict())
        throw FatalIOError("parameter '" + e->keyword() +
                               "' must be a dictionary: { entry <file>/<path>; values (...); }"
                               " or named sets { name { <file>/<path> value; } }",
                           *e);
      const Dictionary& pd = e->dict();
      Parameter p;
      p.name = e->keyword();
      if (pd.found("entry") && !pd.isDict("entry")) {
        const Entry& entry = pd.lookupEntry("entry");
        p.list = true;
        const std::string path = pd.get<word>("entry");
        const Entry& valuesEntry = pd.lookupEntry("values");
        std::vector<std::string> values;
        for (const auto& t : valuesEntry.tokens())
          if (t.kind != Token::Kind::Punctuation) values.push_back(t.text);
        if (values.empty()) throw FatalIOError("values of parameter '" + p.name + "' is empty", valuesEntry);
        std::vector<std::string> given;
        if (pd.found("names")) {
          given = pd.get<std::vector<word>>("names");
          if (given.size() != values.size())
            throw FatalIOError(
                "names has " + std::to_string(given.size()) + " names for " + std::to_string(values.size()) + " values",
                pd.lookupEntry("names"));
        }
        for (std::size_t i = 0; i < values.size(); ++i) {
          Level l;
          l.name = given.empty() ? p.name + "-" + safeName(values[i]) : given[i];
          l.number = numberOf(values[i]);
          l.settings.push_back({path, values[i], where(entry)});
          p.levels.push_back(std::move(l));
        }
      } else {
        for (const auto& le : pd.entries()) {
          le->markUsed();
          if (!le->isDict())
            throw FatalIOError("level '" + le->keyword() + "' of parameter '" + p.name +
                                   "' must be a dictionary of settings (or give the parameter `entry` and `values`)",
                               *le);
          Level l;
          l.name = le->keyword();
          if (le->dict().found("case")) l.baseCase = caseOf(le->dict(), "case", s.caseDir);
          l.settings = settingsOf(le->dict(), {"case"});
          p.levels.push_back(std::move(l));
        }
        if (p.levels.empty()) throw FatalIOError("parameter '" + p.name + "' has no levels", *e);
      }
      std::set<std::string> levelNames;
      for (const auto& l : p.levels)
        if (!levelNames.insert(safeName(l.name)).second)
          throw FatalIOError("parameter '" + p.name + "' has two levels named '" + l.name + "'", *e);
      names.insert(p.name);
      s.parameters.push_back(std::move(p));
    }
  }

  if (const Dictionary* ms = d.findDict("metrics")) {
    for (const auto& e : ms->entries()) {
      e->markUsed();
      if (!e->isDict()) throw FatalIOError("metric '" + e->keyword() + "' must be a dictionary", *e);
      if (isCostColumn(e->keyword()) || names.count(e->keyword()))
        throw FatalIOError("metric name '" + e->keyword() + "' is taken by a parameter or a cost column", *e);
      s.metrics.push_back(readMetric(e->dict(), e->keyword(), s.caseDir));
    }
  }
  const auto known = [&](const std::string& c) {
    if (isCostColumn(c) || names.count(c)) return true;
    return std::any_of(s.metrics.begin(), s.metrics.end(), [&](const Metric& m) { return m.name == c; });
  };
  std::string columnsText;
  for (const auto& c : costColumns()) columnsText.append(" ").append(c.name);
  for (const auto& m : s.metrics) columnsText += " " + m.name;
  for (const auto& n : names) columnsText += " " + n;

  if (const Dictionary* bs = d.findDict("bounded")) {
    for (const auto& e : bs->entries()) {
      e->markUsed();
      if (!e->isDict() || !known(e->keyword()))
        throw FatalIOError(
            "bounded: '" + e->keyword() + "' must be a metric or cost column { min; max; } of:" + columnsText, *e);
      Bound b;
      b.metric = e->keyword();
      b.min = e->dict().getOrDefault<scalar>("min", -1e300);
      b.max = e->dict().getOrDefault<scalar>("max", 1e300);
      b.where = where(*e);
      s.bounds.push_back(b);
    }
  }

  if (const Dictionary* ps = d.findDict("plots")) {
    for (const auto& e : ps->entries()) {
      e->markUsed();
      if (!e->isDict()) throw FatalIOError("plot '" + e->keyword() + "' must be a dictionary", *e);
      const Dictionary& pd = e->dict();
      Plot p;
      p.name = e->keyword();
      p.x = pd.get<word>("x");
      p.y = pd.get<word>("y");
      p.series = pd.getOrDefault<word>("series", "");
      for (const auto& [key, column] : {std::pair<const char*, const std::string*>{"x", &p.x}, {"y", &p.y}})
        if (!known(*column))
          throw FatalIOError("plot " + std::string(key) + " '" + *column + "' is none of:" + columnsText,
                             pd.lookupEntry(key));
      if (!p.series.empty() && !names.count(p.series))
        throw FatalIOError("plot series '" + p.series + "' is not a parameter", pd.lookupEntry("series"));
      p.xLabel = pd.getOrDefault<word>("xLabel", "");
      p.yLabel = pd.getOrDefault<word>("yLabel", "");
      p.logX = pd.getOrDefault<bool>("logX", false);
      p.logY = pd.getOrDefault<bool>("logY", false);
      p.pareto = pd.getOrDefault<bool>("pareto", false);
      p.fitOrder = pd.getOrDefault<bool>("fitOrder", false);
      s.plots.push_back(p);
    }
  }

  if (const Dictionary* sd = d.findDict("stability")) {
    Stability st;
    st.series = sd->getOrDefault<word>("series", "");
    if (!st.series.empty() && !names.count(st.series))
      throw FatalIOError("stability series '" + st.series + "' is not a parameter", sd->lookupEntry("series"));
    for (const char* axis : {"x", "y"}) {
      const Dictionary* ad = sd->findDict(axis);
      if (!ad) {
        if (std::string(axis) == "x") throw FatalIOError("stability needs an axis x { entry; range (lo hi); }", *sd);
        continue;
      }
      StabilityAxis a;
      a.entry = ad->get<word>("entry");
      a.name = ad->getOrDefault<word>("name", a.entry.substr(a.entry.rfind('/') + 1));
      const auto range = ad->get<std::vector<scalar>>("range");
      a.log = ad->getOrDefault<bool>("log", false);
      if (range.size() != 2 || !(range[0] < range[1]) || (a.log && !(range[0] > 0)))
        throw FatalIOError("range needs (lo hi) with lo < hi (and lo > 0 with log yes)", ad->lookupEntry("range"));
      a.lo = range[0];
      a.hi = range[1];
      a.factor = ad->getOrDefault<scalar>("factor", 1.0);
      if (!(a.factor > 0)) throw FatalIOError("factor must be > 0", ad->lookupEntry("factor"));
      a.points = ad->getOrDefault<label>("points", 5);
      if (a.points < 2) throw FatalIOError("points must be at least 2", ad->lookupEntry("points"));
      a.tolerance = ad->getOrDefault<scalar>("tolerance", 0.0);
      if (a.tolerance < 0) throw FatalIOError("tolerance must be >= 0", ad->lookupEntry("tolerance"));
      a.where = where(ad->lookupEntry("entry"));
      st.axes.push_back(a);
    }
    if (st.axes.size() == 2 && st.axes[1].tolerance > 0)
      throw FatalIOError("only x is refined by bisection: tolerance belongs in x", *sd->findDict("y"));
    s.stability = st;
  }

  // A misspelt keyword would silently change the study: it is an error here.
  for (const Entry* e : d.unusedEntries()) {
    if (e->keyword() == "FoamFile") continue;
    throw FatalIOError("keyword '" + e->keyword() + "' is not a studyDict keyword (misspelt?)", *e);
  }

  // Every setting must name a dictionary of the case it is applied to. A
  // swept entry (a list parameter's, a stability axis') must be one the case
  // has: sweeping a misspelt one would vary nothing. A named set or `set` may
  // add an entry (a model's keyword), with a warning.
  const auto check = [](const fs::path& base, const Setting& st, bool mustExist) {
    const auto [file, entry] = resolveSetting(base, st);
    if (Dictionary::fromFile(file).found(entry)) return;
    const std::string msg = st.where + ": " + file.string() + " has no entry '" + entry + "'";
    if (mustExist) throw FatalError(msg + " to vary (misspelt?)");
    warning(msg + ": the study adds it");
  };
  for (const auto& st : s.common) check(s.baseCase, st, false);
  for (const auto& p : s.parameters) {
    for (const auto& l : p.levels)
      for (const auto& st : l.settings) check(l.baseCase.value_or(s.baseCase), st, p.list);
  }
  if (s.stability)
    for (const auto& a : s.stability->axes) check(s.baseCase, {a.entry, "", a.where}, true);
  return s;
}

void addLevel(Variant& v, const Parameter& p, const Level& l) {
  if (!v.name.empty()) v.name += '_';
  v.name += safeName(l.name);
  v.level[p.name] = l.name;
  v.number[p.name] = l.number;
  if (l.baseCase) v.baseCase = *l.baseCase;
  v.settings.insert(v.settings.end(), l.settings.begin(), l.settings.end());
}

void writeAtomically(const fs::path& file, const std::string& text) {
  const fs::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << text;
    if (!out) throw FatalError("cannot write " + tmp.string());
  }
  fs::rename(tmp, file);
}

std::string formatNumber(double v, int precision) {
  if (std::isnan(v)) return "";
  std::ostringstream ss;
  ss << std::setprecision(precision) << v;
  return ss.str();
}

std::vector<Variant> variants(const Study& s) {
  std::vector<Variant> out(1);
  out[0].baseCase = s.baseCase;
  out[0].settings = s.common;
  for (const auto& p : s.parameters) {
    std::vector<Variant> next;
    for (const auto& v : out) {
      for (const auto& l : p.levels) {
        Variant w = v;
        addLevel(w, p, l);
        next.push_back(std::move(w));
      }
    }
    out = std::move(next);
  }
  if (out.size() == 1 && out[0].name.empty()) out[0].name = "base";
  return out;
}

Series runSeries(const fs::path& file, const std::string& x, const std::string& y) {
  // A function object writes to postProcessing/<name>/<startTime>/: a run
  // resumed at t writes the rest to <t>/. The parts are joined in time order,
  // each later part replacing the rows of the earlier ones from its start.
  const fs::path timeDir = file.parent_path(), objectDir = timeDir.parent_path();
  std::vector<std::pair<double, fs::path>> parts;
  char* end = nullptr;
  std::strtod(timeDir.filename().c_str(), &end);
  if (end && *end == '\0' && fs::is_directory(objectDir)) {
    for (const auto& e : fs::directory_iterator(objectDir)) {
      const std::string n = e.path().filename().string();
      const double t = std::strtod(n.c_str(), &end);
      if (!n.empty() && *end == '\0' && fs::is_regular_file(e.path() / file.filename()))
        parts.push_back({t, e.path() / file.filename()});
    }
    std::sort(parts.begin(), parts.end());
  }
  if (parts.size() <= 1) return series(readTable(file), x, y);
  Series joined;
  for (const auto& [start, path] : parts) {
    const Series part = series(readTable(path), x, y);
    if (part.x.empty()) continue;
    while (!joined.x.empty() && joined.x.back() >= part.x.front()) {
      joined.x.pop_back();
      joined.y.pop_back();
    }
    joined.x.insert(joined.x.end(), part.x.begin(), part.x.end());
    joined.y.insert(joined.y.end(), part.y.begin(), part.y.end());
  }
  return joined;
}

MetricValue evaluate(const Metric& m, const fs::path& runDir) {
  MetricValue r;
  const fs::path file = runDir / m.file;
  if (!fs::is_regular_file(file)) {
    r.note = "no " + m.file;
    return r;
  }
  try {
    Series sim = runSeries(file, m.x, m.y);
    for (auto& x : sim.x) x *= m.xScale;
    for (auto& y : sim.y) y *= m.yScale;
    if (m.type == "timeSeries") {
      const Series ref = series(readTable(m.reference), m.referenceX, m.referenceY);
      const auto e = seriesError(sim, ref, m.norm, m.relative, m.lo, m.hi, m.shift);
      r.value = e.error / m.scale;
      if (m.shift > 0) r.shift = e.shift;
      if (!std::isfinite(r.value)) r.note = "the run does not cover the reference window";
    } else if (m.type == "final") {
      const double v = statistic(sim, "last", m.lo, m.hi);
      r.value = std::abs(v - m.value) / (m.relative ? std::abs(m.value) : 1.0) / m.scale;
    } else if (m.type == "noise") {
      r.value = noise(sim, m.average, m.lo, m.hi) / m.scale;
    } else {
      if (m.average > 0) sim = movingAverage(sim, m.average);
      const double v = statistic(sim, m.op, m.lo, m.hi, m.level);
      if (std::isnan(m.value))
        r.value = v / m.scale;
      else
        r.value = std::abs(v - m.value) / (m.relative ? std::abs(m.value) : 1.0) / m.scale;
    }
  } catch (const FatalError& e) {
    r.note = e.what();
  }
  return r;
}

}  // namespace Spume::study
