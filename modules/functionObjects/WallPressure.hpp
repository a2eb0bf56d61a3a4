#pragma once
// wallPressure: a pressure sensor on a wall, as an experiment has one. The
// sensor is a patch of the wall's surface (a segment in 2D, a disc or a
// rectangle in 3D) given by its centre, the wall's normal (into the fluid)
// and its size; it reports the pressure the fluid exerts on that area.
//
// The patch is covered by sample points, at most min(l0, size)/4 apart, each
// standing for an equal part of the area (so a sensor smaller than a particle
// is still the area average of what lies under it). Per point q:
//
// - wet when some fluid particle lies within the radius R of q; a dry point
//   reads 0, so a sensor the water has not reached, or has left, reads 0.
// - pressureFrom wallParticles: the pressure of the wall particle nearest
//   to q (within l0), for a method that solves the pressure on its wall
//   particles (MPS: the pressure equation holds there).
// - pressureFrom fluid: the fluid's pressure extrapolated to q, the wall
//   pressure of Adami, Hu & Adams 2012 (J. Comput. Phys. 231, 7057-7075,
//   eq. 27) for a wall at rest:
//
//     p(q) = sum_f w_f (p_f + rho_f g . (q - x_f)) / sum_f w_f,
//     w(r) = (1 - r/R)^4 (1 + 4 r/R), r < R (Wendland C2, as probes),
//
//   over the fluid particles f within R. It needs no wall particle at all,
//   so it holds for any boundary model (SPH's dynamic boundary, whose wall
//   particles carry an equation-of-state pressure that is not the wall's;
//   distance-function walls).
// - pressureFrom auto: wallParticles when the solver solves its wall
//   particles' pressure (ParticleSolver::solvesWallPressure: mps with wall
//   particles), fluid otherwise (wcsph, explicitMps, distance walls).
//
// The sensor's pressure is the mean over its points (dry points count as 0).
// It is evaluated every step; each row gives that mean averaged over the time
// since the previous row (trapezoidal rule over the steps), so a row every
// millisecond says what a sensor sampled every step says, averaged, and not
// whatever the step before the row held. Each row also gives the value of
// the last step, the wet fraction of the area and the number of particles
// that contributed. The wall is at rest and g is physicalProperties' g
// (bodyForces are not in the hydrostatic term).
//
// Writes postProcessing/<name>/<startTime>/wallPressure.dat.
#include <fstream>
#include <memory>
#include <vector>

#include "FlushClock.hpp"
#include "SensorSupport.hpp"
#include "particles/NeighbourSearch.hpp"
#include "solver/FunctionObject.hpp"

namespace Spume {

class WallPressure final : public FunctionObject {
 public:
  WallPressure(const std::string& name, const Dictionary& dict, Case& c);
  static std::vector<KeywordInfo> keywords();
  void execute() override;
  void write() override { out_->flush(); }
  void end() override { out_->flush(); }

  // The last step's area-averaged pressure, its wet fraction, the particles
  // that contributed to it.
  scalar pressure() const { return pNow_; }
  scalar wetFraction() const { return wetNow_; }
  label contributors() const { return usedNow_; }
  // The sensor's area (2D: per metre of depth) and sample points.
  scalar area() const { return area_; }
  const std::vector<Vec3>& samplePoints() const { return points_; }
  bool fromWallParticles() const { return fromWall_; }

 private:
  void gather();
  void sample();

  std::vector<Vec3> points_;
  scalar area_ = 0;
  scalar radius_ = 0;
  bool fromWall_ = false;
  std::vector<char> fluidType_, wallType_;  // by type index
  Vec3 g_ = Vec3::Zero();
  scalar rho_ = 0;  // when the particles have no rho field
  sensors::RowClock rows_;

  scalar pNow_ = 0, wetNow_ = 0;
  label usedNow_ = 0;
  // The time integral of the pressure since the last row.
  scalar tPrev_ = 0, pPrev_ = 0, rowStart_ = 0, integral_ = 0;

  std::vector<label> inBox_;
  // The particles near the sensor (of all ranks): positions, types, p, rho.
  std::vector<Vec3> boxX_;
  std::vector<label> boxType_;
  std::vector<scalar> boxP_, boxRho_;
  std::vector<Vec3> searchX_;
  std::vector<unsigned char> needsRow_;
  std::unique_ptr<NeighbourSearch> search_;
  NeighbourList list_;
  std::vector<char> used_;
  std::unique_ptr<std::ofstream> out_;
  FlushClock flush_;
};

}  // namespace Spume
