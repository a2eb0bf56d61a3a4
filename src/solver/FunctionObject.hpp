#pragma once
// Function objects: measurements run after every step (execute) and at write
// times (write), chosen by `type` in controlDict's `functions` dictionary.
// Output goes to <case>/postProcessing/<name>/<startTime>/ as OpenFOAM does.
#include <filesystem>
#include <memory>
#include <string>

#include "registry/RunTimeSelectionTable.hpp"
#include "solver/Case.hpp"

namespace Spume {

class FunctionObject {
 public:
  static constexpr const char* familyName = "functionObject";
  static constexpr const char* pluginName = "functionObjects";
  // (name, its dictionary, the case)
  using Table = RunTimeSelectionTable<FunctionObject, const std::string&, const Dictionary&, Case&>;

  FunctionObject(const std::string& name, const Dictionary& dict, Case& c);
  virtual ~FunctionObject() = default;

  const std::string& name() const { return name_; }
  virtual void execute() = 0;
  virtual void write() {}
  virtual void end() {}

 protected:
  // postProcessing/<name>/<startTime>/, created on first use.
  std::filesystem::path outputDir() const;
  std::string name_;
  Case& case_;
  std::string startTimeName_;
};

}  // namespace Spume
