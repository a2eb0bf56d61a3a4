#pragma once
// The domain box of system/controlDict (optional):
//
//   domain { min (0 0 0); max (0.02 0.02 0); periodic (x); outside error; }
//
// `outside`: a particle that leaves the box along a non-periodic direction
// stops the run (error) or is removed (remove). `periodic`: the directions
// (x, y, z) along which the box is a period: a particle that leaves through
// one face comes back through the other (the driver wraps it after every
// step), and every solver sees the pairs across the faces at their minimum
// image. A period must hold at least two kernel radii, so that no particle
// meets another twice.
#include <array>

#include "core/types.hpp"
#include "dictionary/Keyword.hpp"

namespace Spume {

struct Domain {
  bool defined = false;
  Vec3 min = Vec3::Zero(), max = Vec3::Zero();
  std::array<bool, 3> periodic{false, false, false};
  bool removeOutside = false;

  // Reads controlDict's domain { } (none: defined false).
  static Domain read(const Dictionary& controlDict, int dimension);
  static std::vector<KeywordInfo> keywords();

  bool anyPeriodic() const { return periodic[0] || periodic[1] || periodic[2]; }
  // The period along each direction: max - min where periodic, 0 elsewhere.
  Vec3 period() const;
  // x moved into [min, max) along the periodic directions.
  Vec3 wrapped(Vec3 x) const;
  // The separation d at its minimum image along the periodic directions.
  Vec3 minimumImage(Vec3 d) const;
  // A FatalError naming `who` unless every period holds two of `radius` (the
  // largest interaction radius), so that no pair is found twice.
  void checkPeriods(scalar radius, const std::string& who) const;
};

}  // namespace Spume
