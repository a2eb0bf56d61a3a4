// A constant inflow through a plane, for every solver: a buffer of wall and
// dummy particles upstream of the inlet plane that moves into the domain at
// the inflow velocity, supplying the fluid behind it the pressure support a
// wall gives, and turning into fluid where it crosses the plane.
//
//   inlet
//   {
//       type         inflow;
//       point        (0 0 0);      // on the inlet plane
//       direction    (1 0 0);      // of the flow (any; normalised)
//       velocity     0.5;          // m/s; or
//       velocityTable "constant/inletSpeed.dat";   // rows "t U", linear between
//       crossSection { type cylinder; point1 (-1 0 0); point2 (1 0 0); radius 0.05; }
//       wallLayers   2;            // buffer layers next to the plane: wall
//       dummyLayers  2;            //   then dummy
//   }
//
// The buffer is the nodes of a lattice at depth (0, N l0] upstream of the
// plane, N = wallLayers + dummyLayers, whose projection onto the plane the
// crossSection solid holds. Along an axis that is the scene lattice
// (particleDict latticeOrigin + (i + 1/2) l0), so the fluid enters in line
// with the fluid spumeGen made; along any other direction it is the inlet's
// own square lattice, point + (i + 1/2) l0 t1 + (j + 1/2) l0 t2 - (k - 1/2)
// l0 d (t1, t2 orthonormal in the plane; in 2D t1 = (-d_y, d_x)).
// Every step each buffer particle moves by the inflow's travel over the step
// (velocity x deltaT, or the integral of the table's speed); a particle at
// depth <= 0 becomes fluid (keeping its fields), one at depth (0, wallLayers
// l0] is wall, deeper ones dummy. When the rearmost layer has moved in by
// l0, a copy of it (every field) is placed l0 behind it, so the buffer stays
// N layers deep and the fluid enters on the lattice, one layer per l0 of
// travel. The buffer is found again by position at every step, so a
// restart needs no extra state; the buffer zone must hold no other wall.
#include <Eigen/Geometry>
#include <cmath>
#include <optional>
#include <sstream>

#include "dictionary/Keyword.hpp"
#include "geometry/Lattice.hpp"
#include "geometry/Region.hpp"
#include "geometry/Solid.hpp"
#include "io/TimeTable.hpp"
#include "parallel/Communicator.hpp"
#include "solver/BoundaryCondition.hpp"

namespace Spume {
namespace {

class Inflow final : public BoundaryCondition {
 public:
  Inflow(const std::string& name, const Dictionary& dict, Case& c)
      : BoundaryCondition(name, dict, c),
        point_(pointKw.read(dict)),
        speed_(0),
        wallLayers_(wallLayersKw.read(dict)),
        dummyLayers_(dummyLayersKw.read(dict)),
        section_(Solid::New(dict.subDict("crossSection"), GeometrySource{c.dimension(), c.path()})) {
    const Vec3 d = directionKw.read(dict);
    const Entry& de = dict.lookupEntry(directionKw.name());
    if (!(d.norm() > 0) || !d.allFinite())
      throw FatalIOError("inflow '" + name + "': direction must be a non-zero vector", de);
    if (c.dimension() == 2 && d.z() != 0)
      throw FatalIOError("inflow '" + name + "': direction must lie in the x-y plane in 2D", de);
    dir_ = d / d.norm();
    axis_ = -1;
    for (int k = 0; k < c.dimension(); ++k)
      if (std::abs(d[k]) > 0 && d.norm() == std::abs(d[k])) axis_ = k;
    if (axis_ >= 0) {
      dir_ = Vec3::Zero();
      dir_[axis_] = d[axis_] > 0 ? 1 : -1;
    }
    // The plane's frame for the inlet's own lattice.
    if (c.dimension() == 2) {
      t1_ = Vec3(-dir_.y(), dir_.x(), 0);
    } else {
      Eigen::Index k = 0;
      dir_.cwiseAbs().minCoeff(&k);
      t1_ = dir_.cross(Vec3::Unit(k)).normalized();
      t2_ = dir_.cross(t1_);
    }
    const bool constant = dict.found(velocityKw.name()), table = dict.found(velocityTableKw.name());
    if (constant == table)
      throw FatalIOError("inflow '" + name + "': give either velocity (m/s) or velocityTable (a file of 't U' rows)",
                         dict);
    if (constant) {
      speed_ = velocityKw.read(dict, 0);
    } else {
      const Entry& e = dict.lookupEntry(velocityTableKw.name());
      const std::string what = "inflow '" + name + "': velocityTable";
      table_ = TimeTable::read(c.path() / velocityTableKw.readEntry(e), 1, what, e);
      for (std::size_t k = 0; k < table_->rows(); ++k)
        if (table_->row(k).x() < 0)
          throw FatalIOError(what + ": a speed below 0 at t = " + std::to_string(table_->times()[k]) +
                                 " (the buffer cannot move back out)",
                             e);
    }
  }
  static std::vector<KeywordInfo> keywords() {
    return {pointKw.info(),
            directionKw.info(),
            velocityKw.info(),
            velocityTableKw.info(),
            {"crossSection", "", "-", "a solid { type box|cylinder|...; } holding the inlet's section", ""},
            wallLayersKw.info(),
            dummyLayersKw.info()};
  }

  bool runsInParallel() const override { return true; }

  void initialise(ParticleSet& p) override {
    l0_ = case_.particleSpacing();
    fluid_ = p.typeIndex("fluid");
    wall_ = p.typeIndex("wall");
    dummy_ = p.typeIndex("dummy");
    auto& U = p.addField<Vec3>("U", Vec3::Zero());
    const Communicator& comm = Communicator::world();
    bool found = false;
    for (std::size_t i = 0; i < p.size() && !found; ++i) found = inBuffer(p, i);
    if (comm.any(found)) return;  // a restart: the buffer is there (on some rank)
    // A fresh start: the lattice nodes of the buffer.
    std::vector<Vec3> nodes = axis_ >= 0 ? sceneLatticeBuffer() : inletLatticeBuffer();
    if (nodes.empty())
      throw FatalIOError("inflow '" + name_ + "': no lattice node of the inlet plane lies in the crossSection",
                         dict_.subDict("crossSection"));
    // In parallel the first rank makes the buffer (the ranks' next halo
    // build sends each particle to its owner).
    globalId next = static_cast<globalId>(comm.max(static_cast<double>(nextId(p))));
    const std::size_t made = nodes.size();
    if (!comm.master()) nodes.clear();
    const std::size_t n0 = p.size();
    p.resize(n0 + nodes.size());
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const std::size_t i = n0 + k;
      p.positions()[i] = nodes[k];
      p.ids()[i] = next++;
      p.types()[i] = typeAt(depth(nodes[k]));
      U[i] = speed(case_.time().value()) * dir_;
    }
    auto& log = case_.log();
    log << "inflow '" << name_ << "': a buffer of " << made << " particles, " << layers() << " layers of "
        << made / layers() << ", entering at ";
    if (table_)
      log << "the speed of its velocityTable\n";
    else
      log << speed_ << " m/s\n";
  }

  Change apply(ParticleSet& p) override {
    const scalar now = case_.time().value(), dt = case_.time().deltaT();
    const Vec3 step = travel(now, dt) * dir_;
    const Vec3 Unow = speed(now) * dir_;
    auto& x = p.positions();
    auto& U = p.field<Vec3>("U");
    auto& type = p.types();
    scalar deepest = -1e300;
    std::vector<label> rear;
    Change change;
    change.moved = true;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!inBuffer(p, i)) continue;
      x[i] += step;
      U[i] = Unow;
      const scalar d = depth(x[i]);
      const label t = typeAt(d);
      change.changed = change.changed || t != type[i];
      type[i] = t;
      if (d > deepest + 1e-6 * l0_) {
        deepest = d;
        rear.clear();
      }
      if (d > deepest - 1e-6 * l0_) rear.push_back(static_cast<label>(i));
    }
    // In parallel the rear layer is the whole buffer's: a rank holds its
    // part of it, or none.
    const Communicator& comm = Communicator::world();
    if (comm.parallel()) {
      const scalar mine = deepest;
      deepest = comm.max(deepest);
      if (mine < deepest - 1e-6 * l0_) rear.clear();
    }
    if (!(deepest > -1e300)) {
      std::ostringstream msg;
      msg << "inflow '" << name_ << "': its buffer is gone at time " << case_.time().value()
          << " (a wall or body left the buffer zone upstream of the inlet plane?)";
      if (comm.parallel()) throw AgreedError(msg.str());
      throw FatalError(msg.str());
    }
    // The rear layer passed the plane in one step: the step moved the buffer
    // further than it is deep, and refilling it would take without end.
    if (!(deepest > 0)) {
      std::ostringstream msg;
      msg << "inflow '" << name_ << "': the buffer moved " << std::abs(travel(now, dt)) << " m in the step to time "
          << case_.time().value() << ", more than its " << layers() << " layers (" << layers() * l0_
          << " m): the inflow velocity is too large for the time step";
      if (comm.parallel()) throw AgreedError(msg.str());
      throw FatalError(msg.str());
    }
    // Keep the buffer `layers` deep: a copy of the rear layer l0 behind it,
    // with ids after every rank's (each rank's copies after the ranks' before it).
    while (deepest + l0_ <= layers() * l0_ * (1 + 1e-9)) {
      const std::size_t n0 = p.size();
      globalId next = nextId(p);
      if (comm.parallel()) {
        next = static_cast<globalId>(comm.max(static_cast<double>(next)));
        const auto counts = comm.allGather(std::vector<std::int64_t>{static_cast<std::int64_t>(rear.size())});
        for (int r = 0; r < comm.rank(); ++r) next += counts[static_cast<std::size_t>(r)];
      }
      p.append(rear);
      change.changed = change.changed || !rear.empty();
      deepest += l0_;
      rear.clear();
      for (std::size_t i = n0; i < p.size(); ++i) {
        p.positions()[i] -= l0_ * dir_;
        p.ids()[i] = next++;
        p.types()[i] = typeAt(deepest);
        rear.push_back(static_cast<label>(i));
      }
    }
    return change;
  }

 private:
  static inline const Keyword<Vec3> pointKw{Keyword<Vec3>::required("point", "m", "a point of the inlet plane")};
  static inline const Keyword<Vec3> directionKw{
      Keyword<Vec3>::required("direction", "-", "direction of the inflow (normalised; in 2D in the x-y plane)")};
  static inline const Keyword<scalar> velocityKw{
      Keyword<scalar>::computed("velocity", "(or velocityTable)", "m/s", "speed of the inflow", Range::positive())};
  static inline const Keyword<word> velocityTableKw{
      "velocityTable", "", "-", "a file of 't U' rows, relative to the case: the speed, linear between rows"};

  scalar speed(scalar t) const { return table_ ? table_->value(t).x() : speed_; }
  // How far the buffer moves over the step of length dt that ends at `now`.
  scalar travel(scalar now, scalar dt) const { return table_ ? table_->integral(now - dt, now).x() : speed_ * dt; }
  static inline const Keyword<label> wallLayersKw{"wallLayers", 2, "-", "buffer layers of wall particles",
                                                  Range::atLeast(1)};
  static inline const Keyword<label> dummyLayersKw{"dummyLayers", 2, "-", "buffer layers of dummy particles behind",
                                                   Range::nonNegative()};

  long layers() const { return wallLayers_ + dummyLayers_; }
  // Upstream distance from the inlet plane.
  scalar depth(const Vec3& x) const {
    return axis_ >= 0 ? dir_[axis_] * (point_[axis_] - x[axis_]) : (point_ - x).dot(dir_);
  }
  // Whether x's projection onto the plane lies in the cross-section.
  bool inSection(const Vec3& x) const {
    Vec3 y = x;
    if (axis_ >= 0)
      y[axis_] = point_[axis_];
    else
      y += depth(x) * dir_;
    return section_->signedDistance(y) < 0;
  }
  // The buffer's nodes at a fresh start: the scene lattice's (an axis) ...
  std::vector<Vec3> sceneLatticeBuffer() const {
    const int dim = case_.dimension();
    const Dictionary& particleDict = case_.optionalDict("system/particleDict");
    const Vec3 origin = Region::latticeOrigin(particleDict, dim);
    particleDict.markAllUsed();  // spumeGen's: its regions are not the run's to report
    BoundBox b = section_->bounds();
    const scalar back = point_[axis_] - dir_[axis_] * layers() * l0_;
    b.min[axis_] = std::min(point_[axis_], back);
    b.max[axis_] = std::max(point_[axis_], back);
    std::vector<Vec3> nodes;
    for (const Vec3& x : latticeNodes(b.min, b.max, origin, l0_, dim))
      if (depth(x) > 0 && depth(x) <= layers() * l0_ * (1 + 1e-9) && inSection(x)) nodes.push_back(x);
    return nodes;
  }
  // ... or the inlet's own (any other direction), as far from `point` as
  // the cross-section's bounds reach.
  std::vector<Vec3> inletLatticeBuffer() const {
    const BoundBox b = section_->bounds();
    const scalar reach = (b.max - b.min).norm() + (point_ - 0.5 * (b.min + b.max)).norm();
    const long m = static_cast<long>(std::ceil(reach / l0_)) + 1;
    const bool is3D = case_.dimension() == 3;
    const long jFirst = is3D ? -m : 0, jEnd = is3D ? m : 1;
    std::vector<Vec3> nodes;
    for (long k = 1; k <= layers(); ++k)
      for (long j = jFirst; j < jEnd; ++j)
        for (long i = -m; i < m; ++i) {
          const scalar a = (static_cast<scalar>(i) + 0.5) * l0_;
          const scalar b2 = is3D ? (static_cast<scalar>(j) + 0.5) * l0_ : 0;
          const Vec3 x = point_ + a * t1_ + b2 * t2_ - (static_cast<scalar>(k) - 0.5) * l0_ * dir_;
          if (inSection(x)) nodes.push_back(x);
        }
    return nodes;
  }
  bool inBuffer(const ParticleSet& p, std::size_t i) const {
    if (p.types()[i] == fluid_) return false;
    const scalar d = depth(p.positions()[i]);
    return d > 0 && d <= (layers() + 0.5) * l0_ && inSection(p.positions()[i]);
  }
  label typeAt(scalar d) const { return d <= 0 ? fluid_ : d <= wallLayers_ * l0_ * (1 + 1e-9) ? wall_ : dummy_; }
  static globalId nextId(const ParticleSet& p) {
    globalId m = 0;
    for (globalId id : p.ids()) m = std::max(m, id + 1);
    return m;
  }

  Vec3 point_, dir_;                            // dir_: unit
  Vec3 t1_ = Vec3::Zero(), t2_ = Vec3::Zero();  // the plane's frame (t2_: 3D)
  scalar speed_;                                // constant velocity, or
  std::optional<TimeTable> table_;              // velocityTable
  long wallLayers_, dummyLayers_;
  std::unique_ptr<Solid> section_;
  int axis_ = -1;  // the axis of dir_, or -1
  scalar l0_ = 0;
  label fluid_ = 0, wall_ = 1, dummy_ = 2;
};

}  // namespace

SPUME_REGISTER(BoundaryCondition, Inflow, "inflow",
               "constant inflow through a plane: a moving buffer of wall and dummy particles that turns into fluid")

}  // namespace Spume
