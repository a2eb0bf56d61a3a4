#pragma once
// surgeFront: the leading edge of the fluid on the floor, the measurement of
// the dam-break experiments of Martin & Moyce (1952), "An experimental study
// of the collapse of liquid columns on a rigid horizontal plane", Phil. Trans.
// R. Soc. Lond. A 244(882), 312-324, and of every particle-method paper since
// (Koshizuka & Oka 1996, Nucl. Sci. Eng. 123, 421-434).
//
//   front = max over counted fluid particles of (x - origin).direction + l0/2
//
// Counted: fluid particles in the band of height bandHeight l0 above the floor
// (floorNormal.x - floorLevel < bandHeight l0; a particle pushed below the
// floor is still fluid on the floor and counts), with at least minNeighbours
// other fluid particles within 1.5 l0, so that an isolated splash drop ahead
// of the surge is not taken for the front (1.5 l0 reaches the 8 (2D) or 18 (3D)
// nearest lattice neighbours; minNeighbours 0 counts every particle). The l0/2 is the
// particle's half width: particles are the centres of lattice cells of size
// l0, so the fluid body ends half a spacing beyond the last centre (at t = 0 the
// front is the column's wall, x = a, not a - l0/2).
//
// With columnWidth a (and g, from this dictionary or constant/physicalProperties)
// the dimensionless Z = front/a and T = t sqrt(2 g/a) of Martin & Moyce follow.
// Writes postProcessing/<name>/<startTime>/surgeFront.dat: "# Time front [Z T]",
// one row every writeEvery steps; "nan" when no fluid particle is on the floor.
#include <fstream>
#include <vector>

#include "FlushClock.hpp"
#include "solver/FunctionObject.hpp"

namespace Spume {

class SurgeFront final : public FunctionObject {
 public:
  SurgeFront(const std::string& name, const Dictionary& dict, Case& c);
  static std::vector<KeywordInfo> keywords();
  void execute() override;
  void write() override { out_.flush(); }
  void end() override { out_.flush(); }
  // The last front position measured (nan if none).
  scalar front() const { return front_; }

 private:
  // A fluid particle near the floor: its distance along direction, its
  // index, and whether it is in the band (the others are only neighbours).
  struct Near {
    scalar s;
    label i;
    bool inBand;
  };
  scalar measure();

  Vec3 direction_, origin_, floorNormal_;
  scalar floorLevel_, l0_, bandHeight_;
  label minNeighbours_, writeEvery_;
  scalar columnWidth_ = 0, g_ = 0;  // columnWidth_ > 0: write Z and T
  std::vector<Near> near_;
  std::vector<label> band_;  // indices into near_ of those in the band
  std::vector<label> low_;   // measure(): the fluid particles below the band plus its reach
  std::vector<Vec3> lowX_;   // their positions (of every rank); Near::i indexes them
  std::ofstream out_;
  FlushClock flush_;
  scalar front_;
};

}  // namespace Spume
