#pragma once
// bodyForce: an acceleration of the fluid given by the scene, not by the
// flow (a tank shaken on a table, a rotating frame, a pressure gradient
// driving a channel), the same physics for every method: each solver adds
// it to the fluid's acceleration and takes its largest value into its
// body-force time-step limit. Models live in libbodyForces.so, listed in
// constant/physicalProperties:
//   bodyForces { shake { type oscillating; amplitude (2 0 0); frequency 1.5; } }
#include <memory>
#include <vector>

#include "registry/RunTimeSelectionTable.hpp"

namespace Spume {

class BodyForce {
 public:
  static constexpr const char* familyName = "bodyForce";
  static constexpr const char* pluginName = "bodyForces";
  using Table = RunTimeSelectionTable<BodyForce, const Dictionary&>;
  virtual ~BodyForce() = default;
  // a[i] += the acceleration of particle i at time t, for every i with
  // moves[i] (the fluid), from its position x[i].
  virtual void add(scalar t, const std::vector<Vec3>& x, const std::vector<char>& moves,
                   std::vector<Vec3>& a) const = 0;

  // The body forces a properties dictionary lists (bodyForces { name {
  // type ...; } ... }), none when it has no such entry.
  static std::vector<std::unique_ptr<BodyForce>> list(const Dictionary& props);
};

// a[i] += every body force at t, for the moving particles (each solver then
// takes the largest |a| of all its accelerations for its time-step limit).
void addBodyForces(const std::vector<std::unique_ptr<BodyForce>>& forces, scalar t, const std::vector<Vec3>& x,
                   const std::vector<char>& moves, std::vector<Vec3>& a);

}  // namespace Spume
