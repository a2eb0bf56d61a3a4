// Models that a third party adds to the MPS solvers without editing
// modules/solvers/mps: built against the solver's public family headers
// (the mpsSolverHeaders interface target), loaded through `libs`.
//   forces { push { type testUniform; acceleration (30 0 0); } }
//       a uniform acceleration of every fluid particle;
//   wall { type testFloor; level 0; }
//       a floor y = level and no wall particles: a fluid particle that has
//       gone below it is mirrored back above and loses its downward velocity.
#include "MpsOptions.hpp"
#include "dictionary/Keyword.hpp"
#include "registry/PluginLoader.hpp"

SPUME_PLUGIN()

namespace Spume {

class TestUniformForce final : public MpsForce {
 public:
  static inline const auto acceleration =
      Keyword<Vec3>::required("acceleration", "m/s^2", "the acceleration of every fluid particle");
  explicit TestUniformForce(const Dictionary& d) : a_(acceleration.read(d)) {}
  static std::vector<KeywordInfo> keywords() { return {acceleration.info()}; }
  void addAcceleration(const MpsContext& c, std::vector<Vec3>& a) const override {
    const auto& type = *c.type;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (type[i] == c.fluid) a[i] += a_;
  }

 private:
  Vec3 a_;
};

class TestFloor final : public MpsWall {
 public:
  static inline const Keyword<scalar> level{"level", 0, "m", "height of the floor"};
  explicit TestFloor(const Dictionary& d) : level_(level.read(d)) {}
  static std::vector<KeywordInfo> keywords() { return {level.info()}; }
  void assignTypes(ParticleSet& p, MpsContext& c) const override {
    c.fluid = p.typeIndex("fluid");
    c.wall = p.findType("wall");
    c.dummy = p.findType("dummy");
  }
  void constrain(const MpsContext& c, std::vector<Vec3>& x, std::vector<Vec3>& U) const override {
    const auto& type = *c.type;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (type[i] == c.fluid && x[i].y() < level_) {
        x[i].y() = 2 * level_ - x[i].y();
        U[i].y() = std::max<scalar>(U[i].y(), 0);
      }
  }

 private:
  scalar level_;
};

SPUME_REGISTER(MpsForce, TestUniformForce, "testUniform", "test: a uniform acceleration")
SPUME_REGISTER(MpsWall, TestFloor, "testFloor", "test: a floor without wall particles")

}  // namespace Spume
