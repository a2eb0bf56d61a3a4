// A wall that moves with a prescribed rigid motion (spumeInfo -family
// motion: linear, rotating, table), for every solver: the wall and dummy
// particles in a solid drawn at time 0 (libgeometry.so) move with it.
//
//   piston
//   {
//       type   movingWall;
//       solid  { type cylinder; point1 (-0.02 0 0); point2 (0 0 0); radius 0.05; }
//       motion { type linear; velocity (1 0 0); rampTime 0.02; }
//   }
//   rotor
//   {
//       type   movingWall;
//       solid  { type cylinder; point1 (0 0 0); radius 0.02; }
//       motion { type rotating; origin (0 0 0); omega 2.5; }
//   }
//
// Each step moves the particles rigidly from where the motion had them at
// the step's start to where it has them at its end (exact for any step:
// a rotation keeps every radius), and sets their velocity to the wall's
// there, so the solvers' no-slip and continuity terms see the moving wall,
// and their angular velocity (field Omega, geometry/NoSlipMirror.hpp), so
// the no-slip mirror takes a turning wall's velocity at its surface.
// The particles are found at the start of the run by position (the solid
// moved back from the start time to time 0), so a restart finds the same
// ones, and followed by id after that. The solid must hold no other wall at
// the start time: a fixed wall inside it would be carried along (draw a
// piston's solid a little inside the pipe it slides in).
#include <algorithm>

#include "dictionary/Keyword.hpp"
#include "geometry/Motion.hpp"
#include "geometry/NoSlipMirror.hpp"
#include "parallel/Communicator.hpp"
#include "solver/BoundaryCondition.hpp"

namespace Spume {
namespace {

class MovingWall final : public BoundaryCondition {
 public:
  MovingWall(const std::string& name, const Dictionary& dict, Case& c)
      : BoundaryCondition(name, dict, c),
        solid_(Solid::New(dict.subDict("solid"), GeometrySource{c.dimension(), c.path()})),
        motion_(Motion::New(dict.subDict("motion"), GeometrySource{c.dimension(), c.path()})) {}
  static std::vector<KeywordInfo> keywords() {
    return {{"solid", "", "-", "the solid { type box|cylinder|...; } holding the wall at time 0", ""},
            {"motion", "", "-", "its motion { type linear|rotating|table; ... } (spumeInfo -family motion)", ""}};
  }

  void initialise(ParticleSet& p) override {
    const label fluid = p.typeIndex("fluid");
    auto& U = p.addField<Vec3>("U", Vec3::Zero());
    auto& Omega = p.addField<Vec3>(bodyAngularVelocityField, Vec3::Zero());
    const scalar t = case_.time().value();
    const RigidTransform T = motion_->at(t);
    const Motion::VelocityField wall = motion_->velocityField(t);
    const auto& x = p.positions();
    const auto& id = p.ids();
    std::size_t count = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.types()[i] != fluid && solid_->signedDistance(T.inverse(x[i])) < 0) {
        if (carried_.size() <= static_cast<std::size_t>(id[i])) carried_.resize(id[i] + 1, 0);
        carried_[id[i]] = 1;
        U[i] = wall(x[i]);
        Omega[i] = wall.W;
        ++count;
      }
    // A parallel run: every rank knows every carried id (a wall particle
    // may migrate to another rank).
    if (const Communicator& comm = Communicator::world(); comm.parallel()) {
      std::vector<globalId> mine;
      for (std::size_t k = 0; k < carried_.size(); ++k)
        if (carried_[k]) mine.push_back(static_cast<globalId>(k));
      for (const globalId k : comm.allGather(mine)) {
        if (carried_.size() <= static_cast<std::size_t>(k)) carried_.resize(k + 1, 0);
        carried_[k] = 1;
      }
      count = static_cast<std::size_t>(comm.sum(static_cast<std::int64_t>(count)));
    }
    if (count == 0)
      throw FatalIOError(
          "movingWall '" + name_ + "': no wall or dummy particle in its solid at time " + std::to_string(t),
          dict_.subDict("solid"));
    case_.log() << "movingWall '" << name_ << "': " << count << " particles\n";
  }

  Change apply(ParticleSet& p) override {
    const scalar t = case_.time().value(), before = t - case_.time().deltaT();
    const RigidTransform from = motion_->at(before), to = motion_->at(t);
    const Motion::VelocityField wall = motion_->velocityField(t);
    auto& x = p.positions();
    auto& U = p.field<Vec3>("U");
    auto& Omega = p.field<Vec3>(bodyAngularVelocityField);
    const auto& id = p.ids();
    Change c;
    const std::size_t n = p.size();
    for (std::size_t i = 0; i < n; ++i)
      if (static_cast<std::size_t>(id[i]) < carried_.size() && carried_[id[i]]) {
        x[i] = to(from.inverse(x[i]));
        U[i] = wall(x[i]);
        Omega[i] = wall.W;
        c.moved = true;
      }
    // On every rank: another rank's moving walls may be its ghosts.
    c.moved = c.moved || Communicator::world().parallel();
    return c;
  }
  bool runsInParallel() const override { return true; }

 private:
  std::unique_ptr<Solid> solid_;
  std::unique_ptr<Motion> motion_;
  std::vector<unsigned char> carried_;  // by particle id
};

}  // namespace

SPUME_REGISTER(BoundaryCondition, MovingWall, "movingWall",
               "wall and dummy particles in a solid moving with a prescribed motion (linear, rotating, table)")

}  // namespace Spume
