#pragma once
// A case directory and everything a run shares: the dictionaries (read once,
// cached, checked for unused keys at the end), the time, the particles.
#include <filesystem>
#include <map>
#include <memory>
#include <ostream>

#include "dictionary/Dictionary.hpp"
#include "particles/ParticleSet.hpp"
#include "solver/Domain.hpp"
#include "time/Time.hpp"

namespace Spume {

class ParticleSolver;
class Decomposition;

class Case {
 public:
  // Reads <dir>/system/controlDict.
  explicit Case(const std::filesystem::path& dir);
  // The controlDict keywords the case itself reads (dimensions).
  static std::vector<KeywordInfo> keywords();

  const std::filesystem::path& path() const { return dir_; }
  std::string name() const;  // the directory's name
  const Dictionary& controlDict() const { return dict("system/controlDict"); }
  int dimension() const { return dimension_; }
  // controlDict's domain { } (defined false without one).
  const Domain& domain() const { return domain_; }

  // A dictionary of the case by relative path ("system/schemes"), parsed on
  // first use. Missing: FatalError naming the path. `optional` gives an empty
  // dictionary instead.
  const Dictionary& dict(const std::string& relPath) const;
  const Dictionary& optionalDict(const std::string& relPath) const;
  bool hasDict(const std::string& relPath) const;

  Time& time() { return *time_; }
  const Time& time() const { return *time_; }
  ParticleSet& particles() { return particles_; }
  const ParticleSet& particles() const { return particles_; }

  // Initial particle spacing l0 (written by spumeGen into the state file).
  scalar particleSpacing() const { return l0_; }
  void setParticleSpacing(scalar l0) { l0_ = l0; }

  // The solver of the run, once spumeRun has made it (null before, and in a
  // program without one): for function objects that ask the method what its
  // fields mean (ParticleSolver::solvesWallPressure).
  const ParticleSolver* solver() const { return solver_; }
  void setSolver(const ParticleSolver* s) { solver_ = s; }

  // The domain decomposition of a parallel run (spumeRun -parallel; null in
  // a serial one): the particles are this rank's (Decomposition.hpp).
  Decomposition* decomposition() const { return decomposition_; }
  void setDecomposition(Decomposition* d) { decomposition_ = d; }

  // The run's log: standard output, on the first rank of a parallel run only.
  std::ostream& log() const;
  // Warn about every key of every dictionary read that nothing looked up.
  void reportUnused() const;

 private:
  std::filesystem::path dir_;
  mutable std::map<std::string, std::unique_ptr<Dictionary>> dicts_;
  int dimension_;
  Domain domain_;
  std::unique_ptr<Time> time_;
  ParticleSet particles_;
  scalar l0_ = 0;
  const ParticleSolver* solver_ = nullptr;
  Decomposition* decomposition_ = nullptr;
};

}  // namespace Spume
