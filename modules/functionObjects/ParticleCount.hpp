#pragma once
// particleCount: the number of particles of one type inside a box, after
// every step (Tokura, Fig. 10: oil particles counted in a box in front of a
// gear). Writes postProcessing/<name>/<startTime>/particleCount.dat with the
// columns Time and count.
#include <fstream>

#include "FlushClock.hpp"
#include "solver/FunctionObject.hpp"

namespace Spume {

class ParticleCount final : public FunctionObject {
 public:
  ParticleCount(const std::string& name, const Dictionary& dict, Case& c);
  static std::vector<KeywordInfo> keywords();
  void execute() override;
  void write() override { out_.flush(); }
  void end() override { out_.flush(); }
  std::size_t count() const { return count_; }

 private:
  Vec3 min_, max_;
  std::string type_;
  std::ofstream out_;
  FlushClock flush_;
  std::size_t count_ = 0;
};

}  // namespace Spume
