#include "dictionary/Keyword.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <mutex>
#include <sstream>

namespace Spume {

bool Range::contains(double v) const {
  if (std::isnan(v)) return false;
  if (std::isinf(v)) return infinity_ && v > 0;
  if (loOpen_ ? !(v > lo_) : !(v >= lo_)) return false;
  if (hiOpen_ ? !(v < hi_) : !(v <= hi_)) return false;
  return true;
}

std::string Range::text() const {
  auto num = [](double v) { return detail::keywordText(scalar(v)); };
  std::string s;
  const bool lo = std::isfinite(lo_), hi = std::isfinite(hi_);
  if (lo && hi)
    s = std::string(loOpen_ ? "(" : "[") + num(lo_) + ", " + num(hi_) + (hiOpen_ ? ")" : "]");
  else if (lo)
    s = std::string(loOpen_ ? "> " : ">= ") + num(lo_);
  else if (hi)
    s = std::string(hiOpen_ ? "< " : "<= ") + num(hi_);
  if (infinity_) s += s.empty() ? "any, or inf" : " or inf";
  return s;
}

namespace detail {

bool appendTrace(const std::string& line) {
  static const char* const file = std::getenv("SPUME_KEYWORD_TRACE");
  if (!file || !*file) return false;
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  std::ofstream(file, std::ios::app) << line << '\n';
  return true;
}

namespace {
bool tracing() { return std::getenv("SPUME_KEYWORD_TRACE") != nullptr; }
}  // namespace

void traceAbsentKeyword(const Dictionary& d, const char* keyword, const char* kind, bool acceptsInfinity) {
  if (!tracing() || d.file().empty() || std::string_view(keyword).find('/') != std::string_view::npos) return;
  std::ostringstream os;
  os << "absent\t" << d.file() << '\t' << d.line() << '\t' << keyword << '\t' << kind << '\t' << acceptsInfinity << '\t'
     << (d.line() <= 1);
  appendTrace(os.str());
}

void traceKeyword(const Entry& e, const char* kind, bool acceptsInfinity) {
  if (!tracing()) return;
  std::ostringstream os;
  os << e.file() << '\t' << e.line() << '\t' << e.keyword() << '\t' << kind << '\t' << acceptsInfinity;
  appendTrace(os.str());
}

std::string keywordText(scalar v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream os;
  os << std::setprecision(15) << v;
  return os.str();
}
std::string keywordText(label v) { return std::to_string(v); }
std::string keywordText(long v) { return std::to_string(v); }
std::string keywordText(bool v) { return v ? "yes" : "no"; }
std::string keywordText(const word& v) { return v; }
std::string keywordText(const Vec3& v) {
  return "(" + keywordText(v.x()) + " " + keywordText(v.y()) + " " + keywordText(v.z()) + ")";
}
std::string keywordText(const std::vector<word>& v) {
  std::string s = "(";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? " " : "") + v[i];
  return s + ")";
}
std::string keywordText(const std::vector<Vec3>& v) {
  std::string s = "(";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? " " : "") + keywordText(v[i]);
  return s + ")";
}

void keywordRangeError(const Entry& e, const Range& r, double value) {
  const std::string dictName = e.owner() ? e.owner()->name() : std::string("?");
  std::string accepted = r.text();
  if (accepted.empty()) accepted = "a finite number";
  throw FatalIOError("keyword '" + e.keyword() + "' in dictionary '" + dictName + "': " + keywordText(scalar(value)) +
                         " is out of range; accepted: " + accepted,
                     e);
}

void checkKeywordValue(const Entry& e, const Range& r, scalar v) {
  if (!r.contains(v)) keywordRangeError(e, r, v);
}
void checkKeywordValue(const Entry& e, const Range& r, label v) { checkKeywordValue(e, r, scalar(v)); }
void checkKeywordValue(const Entry& e, const Range& r, long v) { checkKeywordValue(e, r, scalar(v)); }
void checkKeywordValue(const Entry& e, const Range& r, const Vec3& v) {
  for (int k = 0; k < 3; ++k) checkKeywordValue(e, r, v[k]);
}
void checkKeywordValue(const Entry& e, const Range& r, const std::vector<Vec3>& v) {
  for (const Vec3& x : v) checkKeywordValue(e, r, x);
}

void checkKeywordChoice(const Entry& e, const std::vector<std::string>& choices, const word& v) {
  for (const auto& c : choices)
    if (c == v) return;
  const std::string dictName = e.owner() ? e.owner()->name() : std::string("?");
  std::string msg = "keyword '" + e.keyword() + "' in dictionary '" + dictName + "': unknown value '" + v + "'";
  const auto close = closestMatches(v, choices, 1);
  msg += "\n    ";
  if (!close.empty()) msg += "did you mean '" + close[0] + "'?  ";
  msg += "accepted:";
  for (const auto& c : choices) msg += " " + c;
  throw FatalIOError(msg, e);
}

}  // namespace detail
}  // namespace Spume
