#pragma once
// probes: fields sampled at fixed points, written as OpenFOAM's probes
// function object writes them (OpenFOAM's sampling library, probes.H).
// A particle method has no mesh to interpolate on, so the value at a probe is
// the Shepard-normalised kernel average of the particles around it
// (Shepard 1968, Proc. 23rd ACM National Conference, 517-524):
//
//   f(x) = sum_j w(|x_j - x|) f_j / sum_j w(|x_j - x|),
//   w(r) = (1 - r/R)^4 (1 + 4 r/R) for r < R, 0 beyond,
//
// the Wendland C2 shape (Wendland 1995, Adv. Comput. Math. 4, 389-396): smooth,
// positive and compact, so a particle entering the radius does not make the
// value jump. Its constant does not matter once normalised. The normalisation
// makes a constant field exact everywhere and a linear field exact where the
// particles around the probe are symmetric about it (sum_j w_j (x_j - x) = 0),
// e.g. at a lattice point or a cell centre in the interior; near a free
// surface or a wall it is a one-sided average, first order in R.
//
// Sampled: fluid and wall particles (particleTypes); dummy particles carry no
// solved pressure in MPS (they take part in the number density only). In 2D
// distances use x and y only. A probe with no sampled particle within R
// writes nan, so a probe that has emptied (a dam-break gauge before the surge
// arrives) is visible as a gap in a plot, not as a false zero.
//
// Writes postProcessing/<name>/<startTime>/<field>.dat for each field: the
// lines "# Probe i (x y z)", then "# Time f0 f1 ...", one row every writeEvery
// steps; vector fields as (x y z) per probe.
#include <fstream>
#include <memory>
#include <vector>

#include "FlushClock.hpp"
#include "solver/FunctionObject.hpp"

namespace Spume {

class Probes final : public FunctionObject {
 public:
  Probes(const std::string& name, const Dictionary& dict, Case& c);
  static std::vector<KeywordInfo> keywords();
  void execute() override;
  void write() override { flushAll(); }
  void end() override { flushAll(); }

  const std::vector<Vec3>& locations() const { return locations_; }
  // The last values sampled, one per probe (nan where empty).
  const std::vector<scalar>& scalarValues(const std::string& field) const;
  const std::vector<Vec3>& vectorValues(const std::string& field) const;

 private:
  struct Output {
    std::string field;
    bool vector;
    std::vector<scalar> s;  // per probe, scalar fields
    std::vector<Vec3> v;    // per probe, vector fields
    std::unique_ptr<std::ofstream> out;
  };
  const Output& output(const std::string& field) const;
  void sample();

  std::vector<Vec3> locations_;
  std::vector<word> particleTypes_;
  scalar radius_;
  label writeEvery_;
  std::vector<Output> outputs_;
  std::vector<scalar> weightSum_;
  std::vector<label> inBox_;  // sample(): the particles in the probes' box
  FlushClock flush_;
  void flushAll();
};

}  // namespace Spume
