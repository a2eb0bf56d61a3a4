#pragma once
// Builds a Dictionary from tokens: entries, sub-dictionaries, values up to
// ';' at bracket depth 0, directives (#include, #includeIfPresent, #remove,
// #inputMode) and $macro substitution with OpenFOAM's scoping rules. Values
// are stored expanded, so a macro never needs expanding twice.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "dictionary/Dictionary.hpp"
#include "dictionary/Tokenizer.hpp"

namespace Spume {

class DictionaryParser {
 public:
  // Limits that keep hostile input from exhausting the stack or the memory.
  static constexpr int maxNesting = 256;
  static constexpr int maxIncludeDepth = 64;
  // Tokens one parse may create, $macro copies included (about 100 bytes each).
  static inline std::size_t maxTokens = 10'000'000;

  static Dictionary parseFile(const std::filesystem::path& file);
  // `name` names the text in messages and is the file includes are relative to.
  static Dictionary parseString(const std::string& text, const std::string& name);
  // The tokens of a value written as text, macros resolved in `scope`.
  static std::vector<Token> parseValue(const std::string& text, const Dictionary& scope);
  // The entry a macro name refers to, by OpenFOAM's scoping rules, or null.
  static const Entry* findMacro(const Dictionary& scope, const std::string& name, const std::string& file, int line);

 private:
  struct ValueResult {
    std::vector<Token> tokens;
    std::shared_ptr<Dictionary> dict;  // set when the value is a single $macro naming a dictionary
    std::size_t begin = 0, end = 0;
    bool hasRange = false;
  };

  std::vector<std::string> includeStack_;  // canonical paths of the files being read
  std::size_t tokenCount_ = 0;
  // Reused for every value, so that each entry's tokens take one exact allocation.
  std::vector<Token> scratch_;

  void parseEntries(Dictionary& dict, Tokenizer& tok, bool inBraces, int depth, bool skipHeader, std::size_t* closeEnd);
  void parseKeywordEntry(Dictionary& dict, Tokenizer& tok, RawToken key, int depth, bool skipHeader);
  ValueResult readValue(const Dictionary& scope, Tokenizer& tok, const std::string& keyword, int keywordLine,
                        bool untilEnd);
  void directive(Dictionary& dict, Tokenizer& tok, const RawToken& t, int depth);
  void include(Dictionary& dict, Tokenizer& tok, const RawToken& t, const RawToken& fileToken, bool optional,
               int depth);
  // #includeEtc "name": the first of $SPUME_ETC/name, $SPUME_DIR/etc/name, the
  // source tree's etc/name and the installation's share/spume/etc/name.
  void includeEtc(Dictionary& dict, Tokenizer& tok, const RawToken& t, const RawToken& fileToken, bool optional,
                  int depth);
  void includeFile(Dictionary& dict, Tokenizer& tok, const RawToken& t, const std::filesystem::path& path, int depth);
  void mergeMacroDict(Dictionary& dict, Tokenizer& tok, const RawToken& t);
  std::filesystem::path includePath(const Dictionary& scope, const Tokenizer& tok, const RawToken& fileToken);
  void appendMacro(std::vector<Token>& out, const Entry& e, const std::string& file, int line);
  void count(std::size_t n, const std::string& file, int line);
  static std::string readFileText(const std::filesystem::path& file, const std::string& displayName,
                                  const std::string& fromFile, int fromLine);
  static Token makeToken(const RawToken& t, const std::string& file);
  // Entries copied by a macro are not where their bytes are: they cannot be edited in place.
  static void clearRanges(Dictionary& d);
  static const Entry* searchIn(const Dictionary& d, const std::string& key, bool recursive);
  static const Entry* dotScoped(const Dictionary& d, const std::string& key, bool recursive, const std::string& macro,
                                const std::string& file, int line);
};

}  // namespace Spume
