// Every dictionary error names the file and the line, with a clear message.
#include <gtest/gtest.h>

#include "dictionary/Dictionary.hpp"

using namespace Spume;

namespace {

struct Caught {
  std::string message;
  std::string file;
  int line = -1;
};

Caught parseError(const std::string& text) {
  try {
    Dictionary::fromString(text, "errors");
  } catch (const FatalIOError& e) {
    return {e.what(), e.file(), e.line()};
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return {};
}

template <class F>
Caught lookupError(F&& f) {
  try {
    f();
  } catch (const FatalIOError& e) {
    return {e.what(), e.file(), e.line()};
  }
  ADD_FAILURE() << "no error";
  return {};
}

void expectError(const std::string& text, const std::string& fragment, int line) {
  const Caught c = parseError(text);
  EXPECT_NE(c.message.find(fragment), std::string::npos) << "message: " << c.message << "\nfor:\n" << text;
  EXPECT_EQ(c.line, line) << c.message;
  EXPECT_EQ(c.file, "errors");
}

}  // namespace

TEST(DictionaryErrors, MissingSemicolon) {
  expectError("a 1;\nb 2\nc 3;\n", "missing ';' after the value of keyword 'b'", 2);
  expectError("s\n{\n  x 1\n}\n", "missing ';' after the value of keyword 'x'", 3);
  expectError("a 1;\nlast (1 2 3)", "missing ';' after the value of keyword 'last'", 2);
  expectError("g (0 1 0)\nh 2;", "missing ';' after the value of keyword 'g'", 1);
}

TEST(DictionaryErrors, ValuesMaySpanLinesWithoutFalseAlarms) {
  const Dictionary d = Dictionary::fromString("v\n(\n 1\n 2\n);\nnu [0 2 -1 0 0 0 0]\n   1e-6;\nw a\n  (1);", "x");
  EXPECT_EQ(d.get<std::vector<label>>("v").size(), 2u);
  EXPECT_DOUBLE_EQ(d.get<scalar>("nu"), 1e-6);
}

TEST(DictionaryErrors, UnbalancedBrackets) {
  expectError("a (1 2;\nb 3;\n", "unbalanced '('", 1);
  expectError("a 1;\nb (1 2));\n", "unbalanced ')'", 2);
  expectError("a (1 2];\n", "unbalanced brackets: ']' closes the '(' opened at line 1", 1);
  expectError("a 1;\n}\n", "unbalanced '}'", 2);
  expectError("s\n{\n  a 1;\n", "unterminated dictionary 'errors/s'", 1);
  expectError("a 1;\n(\n", "expected a keyword, found '('", 2);
}

TEST(DictionaryErrors, UnterminatedStringAndComment) {
  expectError("a 1;\nb \"open;\nc 2;\n", "unterminated string", 2);
  expectError("a 1;\n/* never closed\n\nb 2;\n", "unterminated comment", 2);
  expectError("a 1;\ncode #{ x\n", "unterminated verbatim block", 2);
}

TEST(DictionaryErrors, Directives) {
  expectError("a 1;\n#frobnicate x\n", "unknown directive '#frobnicate'", 2);
  expectError("\n\n#includeEtc \"caseDicts/noSuchFile\"\n", "cannot find 'caseDicts/noSuchFile' in Spume's etc", 3);
  expectError("#includeEtc \"/abs/file\"\n", "relative to Spume's etc directory", 1);
  expectError("\n#includeEtc \"../../etc/passwd\"\n", "relative to Spume's etc directory", 2);
  expectError("\n\n#includeFunc probes\n", "'#includeFunc' is not supported", 3);
  expectError("#include \"no/such/file\"\n", "cannot find include file 'no/such/file'", 1);
  expectError("\n#include ;\n", "expected a file name after '#include'", 2);
  testing::internal::CaptureStderr();
  const Dictionary d = Dictionary::fromString("#inputMode merge\na 1;", "x");
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("#inputMode is ignored"), std::string::npos);
  EXPECT_EQ(d.get<label>("a"), 1);
}

TEST(DictionaryErrors, MacroNotFound) {
  const Caught c = parseError("value 1;\nsub\n{\n  x $valeu;\n}\n");
  EXPECT_NE(c.message.find("macro '$valeu' is undefined in dictionary 'errors/sub'"), std::string::npos) << c.message;
  EXPECT_NE(c.message.find("did you mean 'value'?"), std::string::npos) << c.message;
  EXPECT_EQ(c.line, 4);
  expectError("a 1;\nb { $a; }\n", "macro '$a' names a value, not a dictionary", 2);
  expectError("a 1;\n\nb { c $..x; }\n", "macro '$..x' is undefined", 3);
  expectError("a $../x;\n", "has no parent", 1);
}

TEST(DictionaryErrors, BadPatternAndNumberKeyword) {
  expectError("\n\"(unclosed\" 1;\n", "invalid regular expression", 2);
  expectError("a 1;\n12 3;\n", "expected a keyword, found '12'", 2);
}

TEST(DictionaryErrors, NestingDepthIsLimited) {
  std::string deep;
  for (int i = 0; i < 300; ++i) deep.append("d").append(std::to_string(i)).append(" { ");
  expectError(deep, "nested deeper than 256", 1);
  std::string brackets = "a ";
  brackets.append(300, '(').append(";");
  expectError(brackets, "nested deeper than 256", 1);
}

TEST(DictionaryErrors, MissingKeywordWithDidYouMean) {
  const Dictionary d = Dictionary::fromString("\n\nsolvers\n{\n  tolerance 1e-6;\n  relTol 0;\n}\n", "fvSolution");
  const Caught c = lookupError([&] { d.subDict("solvers").get<scalar>("tolerence"); });
  EXPECT_NE(c.message.find("keyword 'tolerence' is undefined in dictionary 'fvSolution/solvers'"), std::string::npos)
      << c.message;
  EXPECT_NE(c.message.find("did you mean 'tolerance'?"), std::string::npos) << c.message;
  EXPECT_EQ(c.file, "fvSolution");
  EXPECT_EQ(c.line, 3);
  const Caught scoped = lookupError([&] { d.get<scalar>("solvers/relTl"); });
  EXPECT_NE(scoped.message.find("keyword 'relTl' is undefined in dictionary 'fvSolution/solvers'"), std::string::npos)
      << scoped.message;
  const Caught none = lookupError([&] { d.get<scalar>("zzzzzzzz"); });
  EXPECT_EQ(none.message, "keyword 'zzzzzzzz' is undefined in dictionary 'fvSolution'");
  EXPECT_EQ(none.line, 1);
}

TEST(DictionaryErrors, WrongTypes) {
  const Dictionary d =
      Dictionary::fromString("a abc;\nb 1.5;\nc maybe;\nd (1 2);\ne 2(1 2 3);\nf { x 1; }\ng 99999999999;", "td");
  const auto check = [&](auto f, const std::string& fragment, int line) {
    const Caught c = lookupError(f);
    EXPECT_NE(c.message.find(fragment), std::string::npos) << c.message;
    EXPECT_EQ(c.line, line) << c.message;
    EXPECT_EQ(c.file, "td");
  };
  check([&] { d.get<scalar>("a"); }, "keyword 'a' in dictionary 'td': expected a scalar, found 'abc'", 1);
  check([&] { d.get<label>("b"); }, "expected a label (an integer), found '1.5'", 2);
  check([&] { d.get<bool>("c"); }, "expected a switch", 3);
  check([&] { d.get<Vec3>("d"); }, "expected a vector (x y z), found '(1 2)'", 4);
  check([&] { d.get<std::vector<label>>("e"); }, "expected a list of labels", 5);
  check([&] { d.get<word>("f"); }, "expected a word, found a sub-dictionary", 6);
  check([&] { d.get<label>("g"); }, "expected a label", 7);
  check([&] { d.subDict("a"); }, "is not a sub-dictionary", 1);
  EXPECT_EQ(d.get<globalId>("g"), 99999999999LL);
}

// A directory where a dictionary file is expected is an error, not an
// empty dictionary (Linux opens a directory as an empty stream).
TEST(DictionaryErrors, ADirectoryIsNotADictionary) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  try {
    Dictionary::fromFile(dir);
    ADD_FAILURE() << "read a directory as a dictionary";
  } catch (const FatalIOError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
}
