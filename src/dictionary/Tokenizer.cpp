#include "dictionary/Tokenizer.hpp"

#include <cstdlib>
#include <string>

#include "core/error.hpp"

namespace Spume {

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
bool isPunct(char c) { return c == ';' || c == '{' || c == '}' || c == '(' || c == ')' || c == '[' || c == ']'; }
bool isLetter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

}  // namespace

// A control character other than white space (a NUL from a binary file or a
// broken editor) is refused where it stands: it would otherwise end up
// inside a keyword or a value, invisible in every message.
Tokenizer::Tokenizer(std::string_view text, std::string file) : text_(text), file_(std::move(file)) {
  int line = 1;
  for (const char c : text_) {
    if (c == '\n') ++line;
    const auto u = static_cast<unsigned char>(c);
    if ((u < 0x20 && !isSpace(c)) || u == 0x7f) {
      static const char* hex = "0123456789abcdef";
      fail(std::string("a control character (byte 0x") + hex[u >> 4] + hex[u & 15] +
               ") in a dictionary: is it a text file?",
           line);
    }
  }
}

bool Tokenizer::isNumber(std::string_view text) {
  if (text.empty() || isSpace(text[0])) return false;
  // strtod needs a terminated buffer; numbers are short, so avoid the heap.
  char small[64];
  std::string large;
  const char* s;
  if (text.size() < sizeof small) {
    text.copy(small, text.size());
    small[text.size()] = '\0';
    s = small;
  } else {
    large.assign(text);
    s = large.c_str();
  }
  char* end = nullptr;
  std::strtod(s, &end);
  return end == s + text.size();
}

void Tokenizer::fail(const std::string& message, int line) const { throw FatalIOError(message, file_, line); }

const RawToken& Tokenizer::peek() {
  if (!haveAhead_) {
    scan(ahead_);
    haveAhead_ = true;
  }
  return ahead_;
}

RawToken Tokenizer::next() {
  if (haveAhead_) {
    haveAhead_ = false;
    return std::move(ahead_);
  }
  RawToken t;
  scan(t);
  return t;
}

bool Tokenizer::atDelimiter(std::size_t p) const {
  if (p >= text_.size()) return true;
  const char c = text_[p];
  if (isSpace(c) || isPunct(c) || c == '"') return true;
  return c == '/' && p + 1 < text_.size() && (text_[p + 1] == '/' || text_[p + 1] == '*');
}

void Tokenizer::skipSpaceAndComments() {
  const std::size_t n = text_.size();
  while (pos_ < n) {
    const char c = text_[pos_];
    if (c == '\n') {
      ++line_;
      ++pos_;
    } else if (isSpace(c)) {
      ++pos_;
    } else if (c == '/' && pos_ + 1 < n && text_[pos_ + 1] == '/') {
      while (pos_ < n && text_[pos_] != '\n') ++pos_;
    } else if (c == '/' && pos_ + 1 < n && text_[pos_ + 1] == '*') {
      const int startLine = line_;
      pos_ += 2;
      for (;;) {
        if (pos_ + 1 >= n) fail("unterminated comment: '/*' without '*/'", startLine);
        if (text_[pos_] == '*' && text_[pos_ + 1] == '/') break;
        if (text_[pos_] == '\n') ++line_;
        ++pos_;
      }
      pos_ += 2;
    } else {
      return;
    }
  }
}

void Tokenizer::scan(RawToken& t) {
  skipSpaceAndComments();
  t.text.clear();
  t.line = line_;
  t.begin = pos_;
  if (pos_ >= text_.size()) {
    t.kind = RawToken::Kind::End;
    t.end = pos_;
    return;
  }
  const char c = text_[pos_];
  if (isPunct(c)) {
    t.kind = RawToken::Kind::Punctuation;
    t.text.assign(1, c);
    ++pos_;
  } else if (c == '"') {
    scanString(t);
  } else if (c == '$') {
    scanVariable(t);
  } else if (c == '#') {
    scanHash(t);
  } else {
    scanWord(t);
  }
  t.end = pos_;
}

// OpenFOAM's rules: a backslash is kept unless it escapes a quote or a newline;
// a bare newline inside a string is an error.
void Tokenizer::scanString(RawToken& t) {
  t.kind = RawToken::Kind::String;
  const int startLine = line_;
  const std::size_t n = text_.size();
  bool escaped = false;
  ++pos_;
  for (;;) {
    if (pos_ >= n) fail("unterminated string: missing closing '\"'", startLine);
    const char c = text_[pos_++];
    if (c == '"') {
      if (!escaped) return;
      t.text.back() = '"';
      escaped = false;
    } else if (c == '\n') {
      if (!escaped) fail("unterminated string: newline before the closing '\"'", startLine);
      t.text.back() = '\n';
      escaped = false;
      ++line_;
    } else {
      escaped = c == '\\' ? !escaped : false;
      t.text.push_back(c);
    }
  }
}

void Tokenizer::scanVariable(RawToken& t) {
  t.kind = RawToken::Kind::Variable;
  const std::size_t n = text_.size();
  ++pos_;
  if (pos_ < n && text_[pos_] == '{') {
    const std::size_t start = ++pos_;
    int depth = 1;
    for (; pos_ < n; ++pos_) {
      const char c = text_[pos_];
      if (c == '\n') fail("unterminated macro: '${' without '}' on the same line", line_);
      if (c == '{') ++depth;
      if (c == '}' && --depth == 0) break;
    }
    if (pos_ >= n) fail("unterminated macro: '${' without '}'", line_);
    t.text.assign(text_.substr(start, pos_ - start));
    ++pos_;
  } else {
    const std::size_t start = pos_;
    while (!atDelimiter(pos_) && text_[pos_] != '$') ++pos_;
    t.text.assign(text_.substr(start, pos_ - start));
  }
  if (t.text.empty()) fail("'$' without a macro name", line_);
}

void Tokenizer::scanHash(RawToken& t) {
  const std::size_t n = text_.size();
  if (pos_ + 1 < n && text_[pos_ + 1] == '{') {
    // A verbatim block, #{ ... #}, kept as written (code for codeStream and friends).
    t.kind = RawToken::Kind::Verbatim;
    const int startLine = line_;
    pos_ += 2;
    const std::size_t start = pos_;
    for (;;) {
      if (pos_ + 1 >= n) fail("unterminated verbatim block: '#{' without '#}'", startLine);
      if (text_[pos_] == '#' && text_[pos_ + 1] == '}') break;
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    t.text.assign(text_.substr(start, pos_ - start));
    pos_ += 2;
    return;
  }
  t.kind = RawToken::Kind::Directive;
  const std::size_t start = ++pos_;
  while (pos_ < n && isLetter(text_[pos_])) ++pos_;
  t.text.assign(text_.substr(start, pos_ - start));
  if (t.text.empty() || !atDelimiter(pos_)) {
    while (!atDelimiter(pos_)) ++pos_;
    fail("unknown directive '" + std::string(text_.substr(start - 1, pos_ - start + 1)) + "'", line_);
  }
}

void Tokenizer::scanWord(RawToken& t) {
  const std::size_t start = pos_;
  const char c = text_[pos_];
  // A number ends at any delimiter, including '(' so that sized lists 3(1 2 3) split.
  const bool maybeNumber =
      (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.' || c == 'i' || c == 'I' || c == 'n' || c == 'N';
  if (maybeNumber) {
    std::size_t e = pos_;
    while (!atDelimiter(e)) ++e;
    if (isNumber(text_.substr(start, e - start))) {
      t.kind = RawToken::Kind::Number;
      t.text.assign(text_.substr(start, e - start));
      pos_ = e;
      return;
    }
  }
  t.kind = RawToken::Kind::Word;
  int depth = 0;
  const std::size_t n = text_.size();
  while (pos_ < n) {
    const char ch = text_[pos_];
    if (ch == '(') {
      ++depth;
    } else if (ch == ')') {
      if (depth == 0) break;
      --depth;
    } else if (atDelimiter(pos_)) {
      break;
    }
    ++pos_;
  }
  t.text.assign(text_.substr(start, pos_ - start));
}

}  // namespace Spume
