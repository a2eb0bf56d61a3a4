// A wall that moves at a constant velocity, for every solver: the wall and
// dummy particles in a solid drawn at time 0 (libgeometry.so) move with it,
// and the solid with them, so that a restart finds them again by position.
//
//   piston
//   {
//       type     translatingWall;
//       solid    { type cylinder; point1 (-0.02 0 0); point2 (0 0 0); radius 0.05; }
//       velocity (1 0 0);
//       rampTime 0.02;     // from rest to the velocity, linearly (default 0: at once)
//   }
//
// Their velocity field is the wall's (the solvers' no-slip and continuity
// terms see the moving wall). The box must hold no other wall at any time
// of the run: a fixed wall it passes over would be carried along (draw the
// solid a little inside the pipe a piston slides in).
#include <sstream>

#include "dictionary/Keyword.hpp"
#include "geometry/Solid.hpp"
#include "solver/BoundaryCondition.hpp"

namespace Spume {
namespace {

class TranslatingWall final : public BoundaryCondition {
 public:
  TranslatingWall(const std::string& name, const Dictionary& dict, Case& c)
      : BoundaryCondition(name, dict, c),
        U_(velocityKw.read(dict)),
        ramp_(rampTimeKw.read(dict)),
        solid_(Solid::New(dict.subDict("solid"), GeometrySource{c.dimension(), c.path()})) {
    if (c.dimension() == 2) U_.z() = 0;
  }
  static std::vector<KeywordInfo> keywords() {
    return {{"solid", "", "-", "the solid { type box|cylinder|...; } holding the wall at time 0", ""},
            velocityKw.info(),
            rampTimeKw.info()};
  }

  void initialise(ParticleSet& p) override {
    fluid_ = p.typeIndex("fluid");
    auto& U = p.addField<Vec3>("U", Vec3::Zero());
    const scalar t = case_.time().value();
    std::size_t count = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (carried(p, i, t)) {
        U[i] = speed(t) * U_;
        ++count;
      }
    if (count == 0)
      throw FatalIOError(
          "translatingWall '" + name_ + "': no wall or dummy particle in its solid at time " + std::to_string(t),
          dict_.subDict("solid"));
    case_.log() << "translatingWall '" << name_ << "': " << count << " particles moving at (" << U_.transpose()
                << ") m/s\n";
  }

  Change apply(ParticleSet& p) override {
    const scalar t = case_.time().value(), before = t - case_.time().deltaT();
    const Vec3 shift = (travel(t) - travel(before)) * U_;
    auto& x = p.positions();
    auto& U = p.field<Vec3>("U");
    Change c;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (carried(p, i, before)) {
        x[i] += shift;
        U[i] = speed(t) * U_;
        c.moved = true;
      }
    return c;
  }

 private:
  static inline const Keyword<Vec3> velocityKw{Keyword<Vec3>::required("velocity", "m/s", "velocity of the wall")};
  static inline const Keyword<scalar> rampTimeKw{
      "rampTime", 0, "s", "time from rest to the velocity, a linear ramp from time 0", Range::nonNegative()};

  // The fraction of the velocity at time t, and the distance over |velocity| travelled by then.
  scalar speed(scalar t) const { return ramp_ > 0 && t < ramp_ ? std::max<scalar>(t, 0) / ramp_ : 1; }
  scalar travel(scalar t) const {
    if (t <= 0) return 0;
    return ramp_ > 0 && t < ramp_ ? 0.5 * t * t / ramp_ : t - 0.5 * ramp_;
  }

  // A wall or dummy particle in the solid as it is at time t.
  bool carried(const ParticleSet& p, std::size_t i, scalar t) const {
    return p.types()[i] != fluid_ && solid_->signedDistance(p.positions()[i] - travel(t) * U_) < 0;
  }

  Vec3 U_;
  scalar ramp_;
  std::unique_ptr<Solid> solid_;
  label fluid_ = 0;
};

}  // namespace

SPUME_REGISTER(BoundaryCondition, TranslatingWall, "translatingWall",
               "wall and dummy particles in a solid moving at a constant velocity (a piston)")

}  // namespace Spume
