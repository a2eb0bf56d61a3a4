#pragma once
// Function objects: measurements run after every step (execute) and at write
// times (write), chosen by `type` in controlDict's `functions` dictionary.
// Output goes to <case>/postProcessing/<name>/<startTime>/ as OpenFOAM does.
// In a parallel run every rank executes each function object on its own
// particles, the object reduces what they found (Communicator::world()) and
// the first rank writes: openOutput opens the file there and nowhere else.
#include <filesystem>
#include <fstream>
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
  // outputDir()/file, opened for writing on the first rank; elsewhere a
  // closed stream that discards what is written to it.
  void openOutput(std::ofstream& out, const std::string& file) const;
  std::unique_ptr<std::ofstream> openOutput(const std::string& file) const;
  std::string name_;
  Case& case_;
  std::string startTimeName_;
};

}  // namespace Spume
