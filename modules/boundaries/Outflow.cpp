// An outflow plane: fluid particles that cross it, in `direction`, leave
// the case (they are removed after the step; the log counts them).
//
//   outlet { type outflow; point (1 0 0); direction (1 0 0); }
#include "dictionary/Keyword.hpp"
#include "parallel/Communicator.hpp"
#include "solver/BoundaryCondition.hpp"

namespace Spume {
namespace {

class Outflow final : public BoundaryCondition {
 public:
  Outflow(const std::string& name, const Dictionary& dict, Case& c)
      : BoundaryCondition(name, dict, c), point_(pointKw.read(dict)), n_(directionKw.read(dict)) {
    if (c.dimension() == 2) n_.z() = 0;
    if (!(n_.norm() > 0))
      throw FatalIOError("outflow '" + name + "': direction has no length", dict.lookupEntry(directionKw.name()));
    n_.normalize();
  }
  static std::vector<KeywordInfo> keywords() { return {pointKw.info(), directionKw.info()}; }

  void initialise(ParticleSet& p) override { fluid_ = p.typeIndex("fluid"); }

  Change apply(ParticleSet& p) override {
    Change c;
    const auto& x = p.positions();
    const auto& type = p.types();
    c.perm.reserve(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
      if (type[i] != fluid_ || (x[i] - point_).dot(n_) <= 0) c.perm.push_back(static_cast<label>(i));
    const std::size_t mine = p.size() - c.perm.size();
    // Counted over the ranks of a parallel run (each removes its own).
    const auto left = static_cast<std::size_t>(Communicator::world().sum(static_cast<std::int64_t>(mine)));
    if (left == 0) return {};
    total_ += left;
    case_.log() << "outflow '" << name_ << "': " << left << " particles left (" << total_ << " in all)\n";
    if (mine == 0) return {};
    p.reorder(c.perm);
    c.changed = true;
    return c;
  }
  bool runsInParallel() const override { return true; }

 private:
  static inline const Keyword<Vec3> pointKw{Keyword<Vec3>::required("point", "m", "a point of the outlet plane")};
  static inline const Keyword<Vec3> directionKw{
      Keyword<Vec3>::required("direction", "-", "normal of the plane, pointing out of the domain")};
  Vec3 point_, n_;
  label fluid_ = 0;
  std::size_t total_ = 0;  // since this run started
};

}  // namespace

SPUME_REGISTER(BoundaryCondition, Outflow, "outflow", "fluid particles that cross a plane leave the case")

}  // namespace Spume
