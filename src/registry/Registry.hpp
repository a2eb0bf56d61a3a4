#pragma once
// The one run-time selection registry of a process. It lives out of line in
// libspumeCore.so: a header-only or static registry would silently split into
// one copy per shared library. Typed access is RunTimeSelectionTable.
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace Spume {

// A keyword a model reads, for spumeInfo and the user.
struct KeywordInfo {
  std::string name;
  std::string defaultValue;  // "" when the keyword is required
  std::string unit;          // "-" when dimensionless
  std::string meaning;
  std::string range = "";  // the values accepted ("> 0", "[0, 1]"), "" when any
};

struct ModelInfo {
  std::string name;
  std::string description;
  std::string library;  // the plugin it came from, or "libspumeCore.so"/the program
  // The model's keywords (Model::keywords), asked for when needed: at
  // registration the keyword objects of other files may not be constructed
  // yet (the order of static initialisation across files is unspecified).
  std::vector<KeywordInfo> (*keywordsOf)() = nullptr;
  std::vector<KeywordInfo> keywords() const { return keywordsOf ? keywordsOf() : std::vector<KeywordInfo>{}; }
  std::shared_ptr<void> factory;  // a RunTimeSelectionTable<...>::Factory
};

struct FamilyInfo {
  std::string name;           // "kernel", "solver", ...
  std::string pluginPattern;  // library that provides the family: "kernels", or "{name}Solver"
  std::map<std::string, ModelInfo> models;
  // The plugin that should provide `model`: "libkernels.so", "libmpsSolver.so".
  std::string pluginFor(const std::string& model) const;
  std::vector<std::string> modelNames() const;  // sorted
};

// With SPUME_KEYWORD_TRACE=<file> in the environment (Keyword.hpp), every
// model selected from an entry appends "select<TAB>family<TAB>model<TAB>file
// <TAB>line" to that file, for the generated keyword test; nothing otherwise.
void traceSelection(const std::string& family, const std::string& model, const std::string& file, int line);

class Registry {
 public:
  static Registry& global();

  FamilyInfo& family(const std::string& name, const std::string& pluginPattern);
  const FamilyInfo* findFamily(const std::string& name) const;
  std::vector<std::string> familyNames() const;

  // Called by registration macros during static initialisation. A duplicate
  // name is recorded as an error (static initialisers must not throw) that
  // the plugin loader turns into a fatal error naming both libraries.
  void add(const std::string& family, const std::string& pluginPattern, ModelInfo info);
  std::vector<std::string> takeErrors();

  // Library whose static initialisers are running (set by the plugin loader).
  void setCurrentLibrary(const std::string& lib) { currentLibrary_ = lib; }
  const std::string& currentLibrary() const { return currentLibrary_; }
  std::size_t countFrom(const std::string& lib) const;
  void removeLibrary(const std::string& lib);

 private:
  Registry() = default;
  std::map<std::string, FamilyInfo> families_;
  std::vector<std::string> errors_;
  std::string currentLibrary_;
};

}  // namespace Spume
