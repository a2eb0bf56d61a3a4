#pragma once
// Dictionaries in OpenFOAM's syntax: `keyword value;`, `name { ... }`, lists,
// vectors, comments, #include, $macros, switches, dimension brackets.
// Every entry remembers its file and line; every lookup marks the entry used,
// so keys that no model read can be reported.
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/error.hpp"
#include "core/types.hpp"

namespace Spume {

class Dictionary;
struct PatternMatcher;

// One lexical token of an entry's value, with where it came from.
struct Token {
  enum class Kind { Word, String, Number, Punctuation, Verbatim };  // Verbatim: a #{ ... #} block
  Kind kind = Kind::Word;
  std::string text;  // as written (a String without its quotes)
  std::string file;
  int line = 0;
  bool isInteger() const;  // a Number with no '.', exponent, inf or nan
  double number() const;   // the value of a Number token
  bool isPunctuation(char c) const { return kind == Kind::Punctuation && text.size() == 1 && text[0] == c; }
};

class Entry {
 public:
  const std::string& keyword() const { return keyword_; }
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  bool isDict() const { return dict_ != nullptr; }
  bool isPattern() const { return pattern_; }  // a quoted regex key
  const Dictionary& dict() const;              // throws if not a dictionary
  const std::vector<Token>& tokens() const { return tokens_; }
  std::string valueString() const;  // the value tokens joined as OpenFOAM prints them
  bool used() const { return used_; }
  void markUsed() const { used_ = true; }
  // The dictionary holding this entry (for messages).
  const Dictionary* owner() const { return owner_; }

 private:
  friend class Dictionary;
  friend class DictionaryParser;
  friend void setEntryInFile(const std::filesystem::path&, const std::string&, const std::string&);
  std::unique_ptr<Entry> clone() const;
  // Compiles the keyword as a full-match regex; FatalIOError at the entry's location if invalid.
  void makePattern();
  bool matches(const std::string& key) const;

  std::string keyword_;
  std::string file_;
  int line_ = 0;
  bool pattern_ = false;
  std::vector<Token> tokens_;
  std::shared_ptr<Dictionary> dict_;
  std::shared_ptr<const PatternMatcher> matcher_;
  const Dictionary* owner_ = nullptr;
  // Byte range of the value in its own file (for in-place editing): the value
  // tokens, or the braces of a sub-dictionary. Entries copied by a $macro have none.
  std::size_t valueBegin_ = 0, valueEnd_ = 0;
  bool hasRange_ = false;
  mutable bool used_ = false;
};

class Dictionary {
 public:
  Dictionary() = default;
  Dictionary(const Dictionary&);
  Dictionary& operator=(const Dictionary&);
  Dictionary(Dictionary&&) noexcept;
  Dictionary& operator=(Dictionary&&) noexcept;
  ~Dictionary();

  // Parse a file (includes resolved relative to it) or a string. The name of a
  // string is also the file its #include paths are relative to.
  static Dictionary fromFile(const std::filesystem::path& file);
  static Dictionary fromString(const std::string& text, const std::string& name = "<string>");

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  // Scoped name for messages: "system/controlDict" or "constant/turbulence/les".
  const std::string& name() const { return name_; }
  const Dictionary* parent() const { return parent_; }
  const Dictionary& topDict() const;

  // Lookup: a plain keyword, then pattern keys (last first). A key may be a
  // scoped path "a/b/c" into sub-dictionaries. found() and isDict() do not
  // count as a use of the entry; the other lookups do.
  bool found(const std::string& key) const;
  const Entry* findEntry(const std::string& key) const;
  const Entry& lookupEntry(const std::string& key) const;   // FatalIOError if absent
  const Dictionary& subDict(const std::string& key) const;  // FatalIOError if absent/not a dict
  const Dictionary* findDict(const std::string& key) const;
  bool isDict(const std::string& key) const;

  // Typed access. Supported T: scalar, label, globalId, bool (switch),
  // word (std::string), Vec3, std::vector<scalar|label|word|Vec3>.
  // A value of the wrong type is a FatalIOError naming file and line.
  template <class T>
  T get(const std::string& key) const;
  template <class T>
  T getOrDefault(const std::string& key, const T& deflt) const {
    return found(key) ? get<T>(key) : deflt;
  }
  // Convert one entry (used by get<T>).
  template <class T>
  static T convert(const Entry& e);

  // Keywords in file order.
  std::vector<std::string> keys() const;
  std::size_t size() const { return entries_.size(); }
  const std::vector<std::unique_ptr<Entry>>& entries() const { return entries_; }

  // Usage tracking: entries (recursively) that no lookup touched. An unused
  // sub-dictionary is one entry; the FoamFile header never counts.
  std::vector<const Entry*> unusedEntries() const;
  // Warn once per unused entry: "keyword 'X' in dictionary 'N' was not used
  // (misspelt?)"; a reported entry counts as used from then on.
  void reportUnused() const;
  void markAllUsed() const;

  // Programmatic construction (tests, spumeGen, the state file). A key that
  // exists is replaced in place.
  void add(const std::string& keyword, const std::string& valueText);  // value parsed as tokens
  Dictionary& addDict(const std::string& keyword);
  void remove(const std::string& keyword);

  // Text form, OpenFOAM style, includes and macros already expanded; indent
  // counts levels of four spaces.
  std::string toString(int indent = 0) const;

 private:
  friend class DictionaryParser;
  friend void setEntryInFile(const std::filesystem::path&, const std::string&, const std::string&);
  std::string file_, name_;
  int line_ = 0;
  const Dictionary* parent_ = nullptr;
  std::vector<std::unique_ptr<Entry>> entries_;
  // Keyword -> entry; the views point into the entries' own keyword strings.
  std::unordered_map<std::string_view, Entry*> index_;
  std::size_t patternCount_ = 0;

  void reparent();
  void rename(const std::string& name);
  // Exact keyword, then patterns last to first; optionally up through the parents.
  const Entry* search(const std::string& key, bool recursive) const;
  const Entry* findScopedPath(const std::string& key, bool markUsed) const;
  // Insert with OpenFOAM's merge rule: a sub-dictionary merges into an existing
  // one of the same name, anything else replaces the old entry in place.
  Entry* insert(std::unique_ptr<Entry> e);
  void mergeFrom(Dictionary&& other);
  void removeAt(std::size_t i);
  void write(std::string& out, int indent) const;
  void collectUnused(std::vector<const Entry*>& out) const;
};

// The conversions get<T> supports, defined in Dictionary.cpp.
template <>
scalar Dictionary::convert<scalar>(const Entry&);
template <>
label Dictionary::convert<label>(const Entry&);
template <>
globalId Dictionary::convert<globalId>(const Entry&);
template <>
bool Dictionary::convert<bool>(const Entry&);
template <>
word Dictionary::convert<word>(const Entry&);
template <>
Vec3 Dictionary::convert<Vec3>(const Entry&);
template <>
std::vector<scalar> Dictionary::convert<std::vector<scalar>>(const Entry&);
template <>
std::vector<label> Dictionary::convert<std::vector<label>>(const Entry&);
template <>
std::vector<word> Dictionary::convert<std::vector<word>>(const Entry&);
template <>
std::vector<Vec3> Dictionary::convert<std::vector<Vec3>>(const Entry&);

// Closest candidates for a misspelt name (edit distance), for "did you mean".
std::vector<std::string> closestMatches(const std::string& name, const std::vector<std::string>& candidates,
                                        std::size_t maxResults = 3);

// Replace the value of entry `path` (a/b/c) in `file`, keeping every other
// byte of the file as it was. Adds the entry at the end of its dictionary if
// absent. Entries that come from an #include or a $macro cannot be set here.
void setEntryInFile(const std::filesystem::path& file, const std::string& path, const std::string& value);

}  // namespace Spume
