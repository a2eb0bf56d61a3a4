#pragma once
// fieldMinMax: the extremes of particle fields over the particles of chosen
// types, after every step (OpenFOAM's fieldMinMax): min and max of a scalar
// field, the largest magnitude of a vector field. Writes
// postProcessing/<name>/<startTime>/fieldMinMax.dat with the columns Time,
// then <f>_min <f>_max per scalar field and <f>_magMax per vector field. A
// study's `bounded` criteria read it (the fastest fluid within k sqrt(2 g H),
// say), as does a user watching a run for trouble.
#include <fstream>

#include "FlushClock.hpp"
#include "solver/FunctionObject.hpp"

namespace Spume {

class FieldMinMax final : public FunctionObject {
 public:
  FieldMinMax(const std::string& name, const Dictionary& dict, Case& c);
  static std::vector<KeywordInfo> keywords();
  void execute() override;
  void write() override { out_.flush(); }
  void end() override { out_.flush(); }

 private:
  struct Field {
    std::string name;
    bool vector;
  };
  std::vector<Field> fields_;
  std::vector<char> types_;
  std::ofstream out_;
  FlushClock flush_;
};

}  // namespace Spume
