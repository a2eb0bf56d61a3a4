#pragma once
// Splits dictionary text into tokens the way OpenFOAM's ISstream does: words
// may contain balanced parentheses (div(phi,U)), strings keep backslashes
// except before a quote, numbers are whatever strtod reads whole, `$name` and
// `#directive` are tokens of their own. Comments are skipped; every token
// carries its line and its byte range in the text.
#include <cstddef>
#include <string>
#include <string_view>

namespace Spume {

struct RawToken {
  enum class Kind { Word, String, Number, Punctuation, Variable, Directive, Verbatim, End };
  Kind kind = Kind::End;
  std::string text;  // Variable: the name without '$' and braces; Directive: without '#'
  int line = 0;
  std::size_t begin = 0, end = 0;
  bool isPunctuation(char c) const { return kind == Kind::Punctuation && text[0] == c; }
};

class Tokenizer {
 public:
  // `text` must outlive the tokenizer; `file` names it in error messages.
  Tokenizer(std::string_view text, std::string file);

  const RawToken& peek();
  RawToken next();
  const std::string& file() const { return file_; }
  std::size_t size() const { return text_.size(); }

  // True if the whole of `text` is a number as strtod reads it.
  static bool isNumber(std::string_view text);

 private:
  std::string_view text_;
  std::string file_;
  std::size_t pos_ = 0;
  int line_ = 1;
  RawToken ahead_;
  bool haveAhead_ = false;

  void scan(RawToken& t);
  void skipSpaceAndComments();
  bool atDelimiter(std::size_t p) const;
  void scanString(RawToken& t);
  void scanVariable(RawToken& t);
  void scanHash(RawToken& t);
  void scanWord(RawToken& t);
  [[noreturn]] void fail(const std::string& message, int line) const;
};

}  // namespace Spume
