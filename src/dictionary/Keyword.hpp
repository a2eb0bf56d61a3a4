#pragma once
// A keyword a model reads, declared once: its name, default, unit, meaning
// and the values it accepts. The same object reads the value (checking it)
// and documents it for spumeInfo, so a documented default cannot drift from
// the one used.
//
//   static inline const Keyword<scalar> delta{"delta", 0.1, "-", "diffusion coefficient", Range::closed(0, 1)};
//   delta_ = delta.read(dict);                          // 0.1 when absent
//   static std::vector<KeywordInfo> keywords() { return {delta.info()}; }
//
// A value outside the range, or not finite (nan, inf), is a FatalIOError at
// the entry's file and line naming the keyword and the range. A required
// keyword (Keyword<T>::required) has no default; a default that depends on
// other input (Keyword<T>::computed) documents its rule as text and takes the
// value when read.
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "dictionary/Dictionary.hpp"
#include "registry/Registry.hpp"

namespace Spume {

// The numbers a keyword accepts: an interval, always finite unless
// allowInfinity (an "unlimited" bound such as maxDeltaT).
class Range {
 public:
  constexpr Range() = default;
  static constexpr Range any() { return {}; }
  static constexpr Range positive() { return Range(0, inf, true, false); }
  static constexpr Range nonNegative() { return Range(0, inf, false, false); }
  static constexpr Range closed(double lo, double hi) { return Range(lo, hi, false, false); }
  static constexpr Range open(double lo, double hi) { return Range(lo, hi, true, true); }
  static constexpr Range atLeast(double lo) { return Range(lo, inf, false, false); }
  // (lo, hi]: lo itself excluded.
  static constexpr Range above(double lo, double hi = inf) { return Range(lo, hi, true, false); }
  constexpr Range orInfinity() const {
    Range r = *this;
    r.infinity_ = true;
    return r;
  }
  bool contains(double v) const;
  // "> 0", "[0, 1]", ">= 1", "any finite number"; with orInfinity, "or inf".
  std::string text() const;

 private:
  static constexpr double inf = std::numeric_limits<double>::infinity();
  constexpr Range(double lo, double hi, bool loOpen, bool hiOpen)
      : lo_(lo), hi_(hi), loOpen_(loOpen), hiOpen_(hiOpen) {}
  double lo_ = -inf, hi_ = inf;
  bool loOpen_ = false, hiOpen_ = false, infinity_ = false;
};

namespace detail {
// The text form of a default, as a user would write it.
std::string keywordText(scalar v);
std::string keywordText(label v);
std::string keywordText(long v);
std::string keywordText(bool v);
std::string keywordText(const word& v);
std::string keywordText(const Vec3& v);
std::string keywordText(const std::vector<word>& v);
std::string keywordText(const std::vector<Vec3>& v);
// With SPUME_KEYWORD_TRACE=<file> in the environment, every keyword read
// through a Keyword appends "file<TAB>line<TAB>keyword<TAB>kind<TAB>inf" to
// that file (inf: 1 when the range accepts inf)
// (the generated keyword test, tests/unit/testKeywordSweep.cpp, finds the
// entries a case's models read this way); nothing otherwise.
void traceKeyword(const Entry& e, const char* kind, bool acceptsInfinity);
// Appends a line to the trace file; false (and nothing) without one.
bool appendTrace(const std::string& line);
// A keyword left at its default: "absent<TAB>file<TAB>line<TAB>keyword<TAB>
// kind<TAB>inf<TAB>top", the dictionary's file and line (top: 1 for a file's
// top level, line 1: copies of a sub-dictionary lose their parent), so that
// the test can add the entry.
void traceAbsentKeyword(const Dictionary& d, const char* keyword, const char* kind, bool acceptsInfinity);
template <class T>
constexpr const char* keywordKind() {
  if constexpr (std::is_same_v<T, scalar>) return "scalar";
  if constexpr (std::is_same_v<T, label> || std::is_same_v<T, long>) return "integer";
  if constexpr (std::is_same_v<T, bool>) return "switch";
  if constexpr (std::is_same_v<T, Vec3>) return "vector";
  if constexpr (std::is_same_v<T, std::vector<Vec3>>) return "vectors";
  return "word";
}
// Throws the range error for a number read from e.
[[noreturn]] void keywordRangeError(const Entry& e, const Range& r, double value);
void checkKeywordValue(const Entry& e, const Range& r, scalar v);
void checkKeywordValue(const Entry& e, const Range& r, label v);
void checkKeywordValue(const Entry& e, const Range& r, long v);
void checkKeywordValue(const Entry& e, const Range& r, const Vec3& v);
void checkKeywordValue(const Entry& e, const Range& r, const std::vector<Vec3>& v);
void checkKeywordChoice(const Entry& e, const std::vector<std::string>& choices, const word& v);
inline void checkKeywordValue(const Entry&, const Range&, bool) {}
inline void checkKeywordValue(const Entry&, const Range&, const word&) {}
inline void checkKeywordValue(const Entry&, const Range&, const std::vector<word>&) {}
}  // namespace detail

template <class T>
class Keyword {
 public:
  // Optional, with a fixed default.
  Keyword(const char* name, T deflt, const char* unit, const char* meaning, Range range = {})
      : name_(name), unit_(unit), meaning_(meaning), default_(std::move(deflt)), range_(range), kind_(Kind::fixed) {
    defaultText_ = detail::keywordText(default_);
  }
  // A word from a fixed list (the error names the list and the closest word).
  Keyword(const char* name, T deflt, const char* meaning,
          std::vector<std::string> choices) requires std::is_same_v<T, word>
      : Keyword(name, std::move(deflt), "-", meaning) {
    choices_ = std::move(choices);
  }
  static Keyword required(const char* name, const char* unit, const char* meaning, Range range = {}) {
    return Keyword(name, unit, meaning, range, "", Kind::required);
  }
  // Optional, with a default that read(dict, value) is given; documented as `rule`.
  static Keyword computed(const char* name, const char* rule, const char* unit, const char* meaning, Range range = {}) {
    return Keyword(name, unit, meaning, range, rule, Kind::computed);
  }

  const char* name() const { return name_; }
  const T& defaultValue() const { return default_; }
  const Range& range() const { return range_; }

  // The value in d (a scoped name "a/b" reaches into sub-dictionaries),
  // checked; the default when absent (FatalIOError for a required keyword).
  T read(const Dictionary& d) const {
    if (kind_ == Kind::computed)
      throw FatalError(std::string("keyword '") + name_ + "': its default is computed: read(dict, default)");
    // A required keyword's lookup gives the located "keyword not found".
    if (kind_ == Kind::required || d.found(name_)) return readEntry(d.lookupEntry(name_));
    traceAbsent(d);
    return default_;
  }
  // A computed default: `deflt` when absent.
  T read(const Dictionary& d, const T& deflt) const {
    if (d.found(name_)) return readEntry(d.lookupEntry(name_));
    traceAbsent(d);
    return deflt;
  }
  // The entry, converted and checked.
  T readEntry(const Entry& e) const {
    detail::traceKeyword(e, detail::keywordKind<T>(), range_.contains(std::numeric_limits<double>::infinity()));
    T v = Dictionary::convert<T>(e);
    if constexpr (std::is_same_v<T, word>) {
      if (!choices_.empty()) detail::checkKeywordChoice(e, choices_, v);
    } else {
      detail::checkKeywordValue(e, range_, v);
    }
    return v;
  }

  KeywordInfo info() const { return {name_, defaultText_, unit_, meaning_, rangeText()}; }

 private:
  enum class Kind { fixed, required, computed };
  void traceAbsent(const Dictionary& d) const {
    detail::traceAbsentKeyword(d, name_, detail::keywordKind<T>(),
                               range_.contains(std::numeric_limits<double>::infinity()));
  }
  Keyword(const char* name, const char* unit, const char* meaning, Range range, const char* rule, Kind kind)
      : name_(name), unit_(unit), meaning_(meaning), defaultText_(rule), range_(range), kind_(kind) {}
  std::string rangeText() const {
    if constexpr (std::is_same_v<T, word>) {
      std::string s;
      for (const auto& c : choices_) s += (s.empty() ? "" : " | ") + c;
      return s;
    } else if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, word> || std::is_same_v<T, std::vector<word>>)
      return "";
    else
      return range_.text();
  }

  const char* name_;
  const char* unit_;
  const char* meaning_;
  std::string defaultText_;
  T default_{};
  Range range_;
  std::vector<std::string> choices_;
  Kind kind_;
};

}  // namespace Spume
