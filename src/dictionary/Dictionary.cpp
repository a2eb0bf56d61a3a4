#include "dictionary/Dictionary.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <limits>
#include <regex>

#include "dictionary/DictionaryParser.hpp"

namespace Spume {

struct PatternMatcher {
  std::regex regex;
};

namespace {

std::vector<std::string> splitPath(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (start <= key.size()) {
    const std::size_t slash = std::min(key.find('/', start), key.size());
    if (slash > start) parts.push_back(key.substr(start, slash - start));
    start = slash + 1;
  }
  return parts;
}

std::string quoted(const std::string& text) {
  std::string s = "\"";
  for (const char c : text) {
    // A newline or quote inside a string is read back only when escaped.
    if (c == '"' || c == '\n') s += '\\';
    s += c;
  }
  return s + '"';
}

std::string tokenText(const Token& t) {
  switch (t.kind) {
    case Token::Kind::String:
      return quoted(t.text);
    case Token::Kind::Verbatim:
      return "#{" + t.text + "#}";
    default:
      return t.text;
  }
}

std::string joinTokens(const std::vector<Token>& tokens) {
  std::string s;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const Token& t = tokens[i];
    if (i > 0) {
      const Token& prev = tokens[i - 1];
      const bool tight = prev.isPunctuation('(') || prev.isPunctuation('[') || t.isPunctuation(')') ||
                         t.isPunctuation(']') || t.isPunctuation(';');
      if (!tight) s += ' ';
    }
    s += tokenText(t);
  }
  return s;
}

bool isHexInteger(const std::string& s, std::size_t i) {
  if (s.size() < i + 3 || s[i] != '0' || (s[i + 1] != 'x' && s[i + 1] != 'X')) return false;
  return std::all_of(s.begin() + i + 2, s.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); });
}

bool toInt64(const Token& t, long long& out) {
  if (!t.isInteger()) return false;
  const std::size_t sign = (t.text[0] == '+' || t.text[0] == '-') ? 1 : 0;
  errno = 0;
  if (isHexInteger(t.text, sign)) {
    const unsigned long long mag = std::strtoull(t.text.c_str() + sign + 2, nullptr, 16);
    if (errno == ERANGE || mag > static_cast<unsigned long long>(std::numeric_limits<long long>::max())) return false;
    out = t.text[0] == '-' ? -static_cast<long long>(mag) : static_cast<long long>(mag);
    return true;
  }
  out = std::strtoll(t.text.c_str(), nullptr, 10);
  return errno != ERANGE;
}

[[noreturn]] void typeError(const Entry& e, const std::string& expected) {
  std::string found;
  if (e.isDict()) {
    found = "a sub-dictionary";
  } else {
    std::string value = e.valueString();
    if (value.size() > 76) value.replace(72, std::string::npos, "...");
    found.append(1, '\'').append(value).append(1, '\'');
  }
  const std::string dictName = e.owner() ? e.owner()->name() : std::string("?");
  throw FatalIOError(
      "keyword '" + e.keyword() + "' in dictionary '" + dictName + "': expected " + expected + ", found " + found, e);
}

const std::vector<Token>& valueTokens(const Entry& e, const char* expected) {
  if (e.isDict()) typeError(e, expected);
  return e.tokens();
}

constexpr std::size_t maxUniformList = 100'000'000;

// The elements of a list value: `(a b c)`, `N(a b c)` or `N{a}`, each element
// one token or one bracketed group, as [begin, end) token ranges.
bool splitList(const std::vector<Token>& t, std::vector<std::pair<std::size_t, std::size_t>>& items) {
  std::size_t i = 0;
  long long declared = -1;
  if (t.size() >= 2 && t[0].kind == Token::Kind::Number && (t[1].isPunctuation('(') || t[1].isPunctuation('{'))) {
    if (!toInt64(t[0], declared) || declared < 0) return false;
    i = 1;
  }
  if (i >= t.size()) return false;
  const bool uniform = t[i].isPunctuation('{');
  if (!uniform && !t[i].isPunctuation('(')) return false;
  const std::size_t last = t.size() - 1;
  if (!t[last].isPunctuation(uniform ? '}' : ')') || last <= i) return false;
  for (std::size_t k = i + 1; k < last;) {
    const Token& tk = t[k];
    if (tk.isPunctuation(')') || tk.isPunctuation(']') || tk.isPunctuation('}')) return false;
    std::size_t end = k + 1;
    if (tk.isPunctuation('(') || tk.isPunctuation('[') || tk.isPunctuation('{')) {
      int depth = 1;
      for (; end < last && depth > 0; ++end) {
        const Token& c = t[end];
        if (c.isPunctuation('(') || c.isPunctuation('[') || c.isPunctuation('{')) ++depth;
        if (c.isPunctuation(')') || c.isPunctuation(']') || c.isPunctuation('}')) --depth;
      }
      if (depth != 0) return false;
    }
    items.emplace_back(k, end);
    k = end;
  }
  if (uniform) {
    if (declared < 0 || items.size() != 1 || static_cast<std::size_t>(declared) > maxUniformList) return false;
    items.assign(static_cast<std::size_t>(declared), items.front());
    return true;
  }
  return declared < 0 || static_cast<std::size_t>(declared) == items.size();
}

bool vectorFrom(const std::vector<Token>& t, std::size_t b, std::size_t e, Vec3& v) {
  if (e - b != 5 || !t[b].isPunctuation('(') || !t[b + 4].isPunctuation(')')) return false;
  for (int k = 0; k < 3; ++k) {
    if (t[b + 1 + k].kind != Token::Kind::Number) return false;
    v[k] = t[b + 1 + k].number();
  }
  return true;
}

// OSA distance (adjacent transpositions cost one), case-insensitive.
std::size_t editDistance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  const auto lower = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1])) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[n][m];
}

}  // namespace

// ---------------------------------------------------------------- Token

bool Token::isInteger() const {
  if (kind != Kind::Number || text.empty()) return false;
  const std::size_t i = (text[0] == '+' || text[0] == '-') ? 1 : 0;
  if (isHexInteger(text, i)) return true;
  return text.size() > i && std::all_of(text.begin() + i, text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

double Token::number() const { return std::strtod(text.c_str(), nullptr); }

// ---------------------------------------------------------------- Entry

const Dictionary& Entry::dict() const {
  if (!dict_) {
    throw FatalIOError("keyword '" + keyword_ + "'" + (owner_ ? " in dictionary '" + owner_->name() + "'" : "") +
                           " is not a sub-dictionary",
                       file_, line_);
  }
  return *dict_;
}

std::string Entry::valueString() const { return joinTokens(tokens_); }

std::unique_ptr<Entry> Entry::clone() const {
  auto e = std::make_unique<Entry>();
  e->keyword_ = keyword_;
  e->file_ = file_;
  e->line_ = line_;
  e->pattern_ = pattern_;
  e->tokens_ = tokens_;
  if (dict_) e->dict_ = std::make_shared<Dictionary>(*dict_);
  e->matcher_ = matcher_;
  e->valueBegin_ = valueBegin_;
  e->valueEnd_ = valueEnd_;
  e->hasRange_ = hasRange_;
  e->used_ = used_;
  return e;
}

// std::regex compiles and matches recursively: deep groups or long subjects
// overflow the stack, so both are bounded (real keys are short).
constexpr std::size_t maxPatternLength = 1024, maxPatternDepth = 32, maxMatchLength = 1024;

void Entry::makePattern() {
  std::size_t depth = 0, deepest = 0;
  for (const char c : keyword_) {
    if (c == '(' || c == '[' || c == '{') deepest = std::max(deepest, ++depth);
    if ((c == ')' || c == ']' || c == '}') && depth > 0) --depth;
  }
  if (keyword_.size() > maxPatternLength || deepest > maxPatternDepth) {
    throw FatalIOError("regular expression keyword too complex (longer than " + std::to_string(maxPatternLength) +
                           " characters or nested deeper than " + std::to_string(maxPatternDepth) + ")",
                       file_, line_);
  }
  try {
    matcher_ = std::make_shared<const PatternMatcher>(PatternMatcher{std::regex(keyword_, std::regex::ECMAScript)});
  } catch (const std::regex_error& err) {
    throw FatalIOError("invalid regular expression \"" + keyword_ + "\" as a keyword: " + err.what(), file_, line_);
  }
}

bool Entry::matches(const std::string& key) const {
  if (!matcher_ || key.size() > maxMatchLength) return false;
  try {
    return std::regex_match(key, matcher_->regex);
  } catch (const std::regex_error&) {
    return false;  // a pathological pattern matches nothing rather than aborting a lookup
  }
}

// ---------------------------------------------------------------- Dictionary

Dictionary::Dictionary(const Dictionary& other)
    : file_(other.file_), name_(other.name_), line_(other.line_), patternCount_(other.patternCount_) {
  entries_.reserve(other.entries_.size());
  for (const auto& e : other.entries_) {
    entries_.push_back(e->clone());
    index_.emplace(entries_.back()->keyword_, entries_.back().get());
  }
  reparent();
}

Dictionary& Dictionary::operator=(const Dictionary& other) {
  if (this != &other) *this = Dictionary(other);
  return *this;
}

Dictionary::Dictionary(Dictionary&& other) noexcept
    : file_(std::move(other.file_)),
      name_(std::move(other.name_)),
      line_(other.line_),
      parent_(other.parent_),
      entries_(std::move(other.entries_)),
      index_(std::move(other.index_)),
      patternCount_(other.patternCount_) {
  other.entries_.clear();
  other.index_.clear();
  other.patternCount_ = 0;
  reparent();
}

// The object keeps its place (parent) in a tree; it takes the other's content.
Dictionary& Dictionary::operator=(Dictionary&& other) noexcept {
  if (this != &other) {
    file_ = std::move(other.file_);
    name_ = std::move(other.name_);
    line_ = other.line_;
    entries_ = std::move(other.entries_);
    index_ = std::move(other.index_);
    patternCount_ = other.patternCount_;
    other.entries_.clear();
    other.index_.clear();
    other.patternCount_ = 0;
    reparent();
  }
  return *this;
}

Dictionary::~Dictionary() = default;

Dictionary Dictionary::fromFile(const std::filesystem::path& file) { return DictionaryParser::parseFile(file); }

Dictionary Dictionary::fromString(const std::string& text, const std::string& name) {
  return DictionaryParser::parseString(text, name);
}

const Dictionary& Dictionary::topDict() const {
  const Dictionary* d = this;
  while (d->parent_) d = d->parent_;
  return *d;
}

void Dictionary::reparent() {
  for (const auto& e : entries_) {
    e->owner_ = this;
    if (e->dict_) e->dict_->parent_ = this;
  }
}

void Dictionary::rename(const std::string& name) {
  name_ = name;
  for (const auto& e : entries_) {
    if (e->dict_) e->dict_->rename(name + "/" + e->keyword_);
  }
}

const Entry* Dictionary::search(const std::string& key, bool recursive) const {
  for (const Dictionary* d = this; d; d = recursive ? d->parent_ : nullptr) {
    if (const auto it = d->index_.find(key); it != d->index_.end()) return it->second;
    if (d->patternCount_ == 0) continue;
    for (auto it = d->entries_.rbegin(); it != d->entries_.rend(); ++it) {
      if ((*it)->pattern_ && (*it)->matches(key)) return it->get();
    }
  }
  return nullptr;
}

const Entry* Dictionary::findScopedPath(const std::string& key, bool markUsed) const {
  const auto use = [markUsed](const Entry* e) {
    if (e && markUsed) e->markUsed();
    return e;
  };
  if (key.find('/') == std::string::npos) return use(search(key, false));
  // A path: the whole key as a keyword, then the walk, and only then patterns
  // on the whole key (".*" would otherwise swallow every path).
  if (const auto it = index_.find(key); it != index_.end()) return use(it->second);
  const auto parts = splitPath(key);
  const Dictionary* d = this;
  std::vector<const Entry*> path;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const Entry* e = d->search(parts[i], false);
    if (!e || (i + 1 < parts.size() && !e->isDict())) {
      path.clear();
      break;
    }
    path.push_back(e);
    if (e->dict_) d = e->dict_.get();
  }
  if (path.empty()) return use(search(key, false));
  if (markUsed) {
    for (const Entry* e : path) e->markUsed();
  }
  return path.back();
}

bool Dictionary::found(const std::string& key) const { return findScopedPath(key, false) != nullptr; }

const Entry* Dictionary::findEntry(const std::string& key) const { return findScopedPath(key, true); }

const Entry& Dictionary::lookupEntry(const std::string& key) const {
  if (const Entry* e = findEntry(key)) return *e;
  // Name the innermost dictionary the path reached and the part missing there.
  const Dictionary* d = this;
  std::string missing = key;
  if (key.find('/') != std::string::npos) {
    const auto parts = splitPath(key);
    for (const auto& part : parts) {
      const Entry* e = d->search(part, false);
      missing = part;
      if (!e || !e->isDict()) break;
      d = e->dict_.get();
    }
  }
  std::string message = "keyword '" + missing + "' is undefined in dictionary '" + d->name_ + "'";
  const auto close = closestMatches(missing, d->keys());
  if (!close.empty()) {
    message += "\n    did you mean";
    for (std::size_t i = 0; i < close.size(); ++i) message += (i ? " or '" : " '") + close[i] + "'";
    message += "?";
  }
  throw FatalIOError(message, d->file_, d->line_);
}

const Dictionary& Dictionary::subDict(const std::string& key) const {
  const Entry& e = lookupEntry(key);
  if (!e.isDict()) {
    throw FatalIOError("keyword '" + key + "' in dictionary '" + name_ + "' is not a sub-dictionary", e.file(),
                       e.line());
  }
  return *e.dict_;
}

const Dictionary* Dictionary::findDict(const std::string& key) const {
  const Entry* e = findScopedPath(key, false);
  if (!e || !e->isDict()) return nullptr;
  findScopedPath(key, true);
  return e->dict_.get();
}

bool Dictionary::isDict(const std::string& key) const {
  const Entry* e = findScopedPath(key, false);
  return e && e->isDict();
}

std::vector<std::string> Dictionary::keys() const {
  std::vector<std::string> k;
  k.reserve(entries_.size());
  for (const auto& e : entries_) k.push_back(e->keyword_);
  return k;
}

void Dictionary::collectUnused(std::vector<const Entry*>& out) const {
  for (const auto& e : entries_) {
    if (!parent_ && e->keyword_ == "FoamFile") continue;
    if (!e->used_) {
      out.push_back(e.get());
    } else if (e->dict_) {
      e->dict_->collectUnused(out);
    }
  }
}

std::vector<const Entry*> Dictionary::unusedEntries() const {
  std::vector<const Entry*> out;
  collectUnused(out);
  return out;
}

void Dictionary::reportUnused() const {
  for (const Entry* e : unusedEntries()) {
    const std::string& dictName = e->owner_ ? e->owner_->name_ : name_;
    warning("keyword '" + e->keyword_ + "' in dictionary '" + dictName + "' was not used (misspelt?)", e->file_,
            e->line_);
    e->markUsed();  // reported once
  }
}

void Dictionary::markAllUsed() const {
  for (const auto& e : entries_) {
    e->used_ = true;
    if (e->dict_) e->dict_->markAllUsed();
  }
}

Entry* Dictionary::insert(std::unique_ptr<Entry> e) {
  e->owner_ = this;
  if (e->dict_) {
    e->dict_->parent_ = this;
    const std::string subName = name_ + "/" + e->keyword_;
    if (e->dict_->name_ != subName) e->dict_->rename(subName);
  }
  const auto it = index_.find(e->keyword_);
  if (it == index_.end()) {
    if (e->pattern_) ++patternCount_;
    Entry* raw = e.get();
    entries_.push_back(std::move(e));
    index_.emplace(raw->keyword_, raw);
    return raw;
  }
  Entry* old = it->second;
  if (old->dict_ && e->dict_) {
    old->dict_->mergeFrom(std::move(*e->dict_));
    return old;
  }
  const auto pos = std::find_if(entries_.begin(), entries_.end(), [old](const auto& p) { return p.get() == old; });
  if (old->pattern_) --patternCount_;
  if (e->pattern_) ++patternCount_;
  index_.erase(it);
  Entry* raw = e.get();
  *pos = std::move(e);
  index_.emplace(raw->keyword_, raw);
  return raw;
}

void Dictionary::mergeFrom(Dictionary&& other) {
  auto incoming = std::move(other.entries_);
  other.entries_.clear();
  other.index_.clear();
  other.patternCount_ = 0;
  for (auto& e : incoming) insert(std::move(e));
}

void Dictionary::removeAt(std::size_t i) {
  const Entry* e = entries_[i].get();
  index_.erase(e->keyword_);
  if (e->pattern_) --patternCount_;
  entries_.erase(entries_.begin() + static_cast<std::ptrdiff_t>(i));
}

void Dictionary::remove(const std::string& keyword) {
  Dictionary* d = this;
  std::string key = keyword;
  if (!index_.count(keyword) && keyword.find('/') != std::string::npos) {
    const auto parts = splitPath(keyword);
    if (parts.empty()) return;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      const auto it = d->index_.find(parts[i]);
      if (it == d->index_.end() || !it->second->dict_) return;
      d = it->second->dict_.get();
    }
    key = parts.back();
  }
  const auto it = d->index_.find(key);
  if (it == d->index_.end()) return;
  for (std::size_t i = 0; i < d->entries_.size(); ++i) {
    if (d->entries_[i].get() == it->second) {
      d->removeAt(i);
      return;
    }
  }
}

void Dictionary::add(const std::string& keyword, const std::string& valueText) {
  auto e = std::make_unique<Entry>();
  e->keyword_ = keyword;
  e->file_ = file_;
  e->tokens_ = DictionaryParser::parseValue(valueText, *this);
  insert(std::move(e));
}

Dictionary& Dictionary::addDict(const std::string& keyword) {
  if (const auto it = index_.find(keyword); it != index_.end() && it->second->dict_) return *it->second->dict_;
  auto e = std::make_unique<Entry>();
  e->keyword_ = keyword;
  e->file_ = file_;
  e->dict_ = std::make_shared<Dictionary>();
  e->dict_->file_ = file_;
  return *insert(std::move(e))->dict_;
}

std::string Dictionary::toString(int indent) const {
  std::string out;
  write(out, indent);
  return out;
}

void Dictionary::write(std::string& out, int indent) const {
  const std::string pad(static_cast<std::size_t>(std::max(indent, 0)) * 4, ' ');
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const Entry& e = *entries_[i];
    const std::string key = e.pattern_ ? quoted(e.keyword_) : e.keyword_;
    if (e.dict_) {
      out += pad + key + '\n' + pad + "{\n";
      e.dict_->write(out, indent + 1);
      out += pad + "}\n";
      if (indent <= 0 && i + 1 < entries_.size()) out += '\n';
    } else if (e.tokens_.empty()) {
      out += pad + key + ";\n";
    } else {
      // OpenFOAM pads keywords to 16 columns.
      out += pad + key + std::string(key.size() < 16 ? 16 - key.size() : 1, ' ') + e.valueString() + ";\n";
    }
  }
}

// ---------------------------------------------------------------- conversions

template <>
scalar Dictionary::convert<scalar>(const Entry& e) {
  const auto& t = valueTokens(e, "a scalar");
  const std::size_t n = t.size();
  if (n == 1 && t[0].kind == Token::Kind::Number) return t[0].number();
  // Dimensioned forms: `[dims] value` and `name [dims] value`.
  if (n >= 3 && t[n - 1].kind == Token::Kind::Number && t[n - 2].isPunctuation(']')) {
    std::size_t open = n - 2;
    while (open > 0 && !t[open - 1].isPunctuation('[')) {
      if (t[open - 1].kind == Token::Kind::Punctuation) typeError(e, "a scalar");
      --open;
    }
    if (open > 0) {
      const std::size_t bracket = open - 1;
      if (bracket == 0 || (bracket == 1 && t[0].kind == Token::Kind::Word)) return t[n - 1].number();
    }
  }
  typeError(e, "a scalar");
}

template <>
globalId Dictionary::convert<globalId>(const Entry& e) {
  const auto& t = valueTokens(e, "an integer");
  long long v = 0;
  if (t.size() != 1 || !toInt64(t[0], v)) typeError(e, "an integer");
  return static_cast<globalId>(v);
}

template <>
label Dictionary::convert<label>(const Entry& e) {
  const auto& t = valueTokens(e, "a label (an integer)");
  long long v = 0;
  if (t.size() != 1 || !toInt64(t[0], v) || v < std::numeric_limits<label>::min() ||
      v > std::numeric_limits<label>::max()) {
    typeError(e, "a label (an integer)");
  }
  return static_cast<label>(v);
}

template <>
bool Dictionary::convert<bool>(const Entry& e) {
  static const char* const expected = "a switch (on off yes no true false y n)";
  const auto& t = valueTokens(e, expected);
  if (t.size() == 1 && t[0].kind == Token::Kind::Word) {
    const std::string& w = t[0].text;
    if (w == "on" || w == "yes" || w == "true" || w == "y") return true;
    if (w == "off" || w == "no" || w == "false" || w == "n") return false;
  }
  typeError(e, expected);
}

template <>
word Dictionary::convert<word>(const Entry& e) {
  const auto& t = valueTokens(e, "a word");
  if (t.size() != 1 || (t[0].kind != Token::Kind::Word && t[0].kind != Token::Kind::String)) typeError(e, "a word");
  return t[0].text;
}

template <>
Vec3 Dictionary::convert<Vec3>(const Entry& e) {
  const auto& t = valueTokens(e, "a vector (x y z)");
  Vec3 v;
  if (!vectorFrom(t, 0, t.size(), v)) typeError(e, "a vector (x y z)");
  return v;
}

template <>
std::vector<scalar> Dictionary::convert<std::vector<scalar>>(const Entry& e) {
  const auto& t = valueTokens(e, "a list of scalars");
  std::vector<std::pair<std::size_t, std::size_t>> items;
  if (!splitList(t, items)) typeError(e, "a list of scalars");
  std::vector<scalar> out;
  out.reserve(items.size());
  for (const auto& [b, end] : items) {
    if (end - b != 1 || t[b].kind != Token::Kind::Number) typeError(e, "a list of scalars");
    out.push_back(t[b].number());
  }
  return out;
}

template <>
std::vector<label> Dictionary::convert<std::vector<label>>(const Entry& e) {
  const auto& t = valueTokens(e, "a list of labels");
  std::vector<std::pair<std::size_t, std::size_t>> items;
  if (!splitList(t, items)) typeError(e, "a list of labels");
  std::vector<label> out;
  out.reserve(items.size());
  for (const auto& [b, end] : items) {
    long long v = 0;
    if (end - b != 1 || !toInt64(t[b], v) || v < std::numeric_limits<label>::min() ||
        v > std::numeric_limits<label>::max()) {
      typeError(e, "a list of labels");
    }
    out.push_back(static_cast<label>(v));
  }
  return out;
}

template <>
std::vector<word> Dictionary::convert<std::vector<word>>(const Entry& e) {
  const auto& t = valueTokens(e, "a list of words");
  std::vector<std::pair<std::size_t, std::size_t>> items;
  if (!splitList(t, items)) typeError(e, "a list of words");
  std::vector<word> out;
  out.reserve(items.size());
  for (const auto& [b, end] : items) {
    if (end - b != 1 || (t[b].kind != Token::Kind::Word && t[b].kind != Token::Kind::String)) {
      typeError(e, "a list of words");
    }
    out.push_back(t[b].text);
  }
  return out;
}

template <>
std::vector<Vec3> Dictionary::convert<std::vector<Vec3>>(const Entry& e) {
  const auto& t = valueTokens(e, "a list of vectors");
  std::vector<std::pair<std::size_t, std::size_t>> items;
  if (!splitList(t, items)) typeError(e, "a list of vectors");
  std::vector<Vec3> out;
  out.reserve(items.size());
  for (const auto& [b, end] : items) {
    Vec3 v;
    if (!vectorFrom(t, b, end, v)) typeError(e, "a list of vectors");
    out.push_back(v);
  }
  return out;
}

template <class T>
T Dictionary::get(const std::string& key) const {
  return convert<T>(lookupEntry(key));
}

template scalar Dictionary::get<scalar>(const std::string&) const;
template label Dictionary::get<label>(const std::string&) const;
template globalId Dictionary::get<globalId>(const std::string&) const;
template bool Dictionary::get<bool>(const std::string&) const;
template word Dictionary::get<word>(const std::string&) const;
template Vec3 Dictionary::get<Vec3>(const std::string&) const;
template std::vector<scalar> Dictionary::get<std::vector<scalar>>(const std::string&) const;
template std::vector<label> Dictionary::get<std::vector<label>>(const std::string&) const;
template std::vector<word> Dictionary::get<std::vector<word>>(const std::string&) const;
template std::vector<Vec3> Dictionary::get<std::vector<Vec3>>(const std::string&) const;

// ---------------------------------------------------------------- did you mean

std::vector<std::string> closestMatches(const std::string& name, const std::vector<std::string>& candidates,
                                        std::size_t maxResults) {
  const std::size_t threshold = std::max<std::size_t>(1, name.size() / 3);
  std::vector<std::pair<std::size_t, std::string>> scored;
  for (const auto& c : candidates) {
    if (c == name) continue;
    if (std::any_of(scored.begin(), scored.end(), [&](const auto& s) { return s.second == c; })) continue;
    const std::size_t d = editDistance(name, c);
    if (d <= threshold) scored.emplace_back(d, c);
  }
  std::sort(scored.begin(), scored.end());
  std::vector<std::string> out;
  for (std::size_t i = 0; i < scored.size() && i < maxResults; ++i) out.push_back(scored[i].second);
  return out;
}

FatalIOError::FatalIOError(const std::string& message, const Entry& where)
    : FatalIOError(message, where.file(), where.line()) {}
FatalIOError::FatalIOError(const std::string& message, const Dictionary& where)
    : FatalIOError(message, where.file(), where.line()) {}

}  // namespace Spume
