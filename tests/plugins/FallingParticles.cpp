// fallingParticles: the test solver. Fluid particles fall under gravity
// without interacting; every step it builds the neighbour list and fills the
// number density n = sum_j w_ij with the kernel system/schemes names, so the
// driver, the neighbour search, the kernels, writing and restart are all
// exercised by one small plugin. `failAtTime` (constant/physicalProperties)
// puts a NaN into U at that time, to test the divergence stop.
#include <cmath>
#include <limits>

#include "numerics/Kernel.hpp"
#include "particles/NeighbourSearch.hpp"
#include "solver/ParticleSolver.hpp"

namespace Spume {

class FallingParticles : public ParticleSolver {
 public:
  explicit FallingParticles(Case& c) : ParticleSolver(c) {
    const Dictionary& props = c.dict("constant/physicalProperties");
    g_ = props.get<Vec3>("g");
    failAt_ = props.getOrDefault<scalar>("failAtTime", std::numeric_limits<scalar>::max());
  }

  void initialise() override {
    const scalar l0 = case_.particleSpacing();
    kernel_ = Kernel::New(case_.dict("system/schemes").subDict("kernel"), case_.dimension(), l0);
    search_ = std::make_unique<NeighbourSearch>(case_.dimension(), kernel_->radius());
    case_.particles().addField<Vec3>("U", Vec3::Zero());
    case_.particles().addField<scalar>("n", 0);
  }

  void updateNeighbours() override { search_->build(case_.particles().positions(), list_); }

  void explicitStep() override {
    auto& p = case_.particles();
    auto& x = p.positions();
    auto& U = p.field<Vec3>("U");
    const scalar dt = case_.time().deltaT();
    const label fluid = p.findType("fluid");
    const auto& type = p.types();
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (type[i] != fluid) continue;
      U[i] += dt * g_;
      x[i] += dt * U[i];
    }
    if (case_.time().value() >= failAt_ && p.size()) U[p.size() / 2].x() = std::nan("");
  }

  void correct() override {
    kernel_->weights(list_, w_);
    auto& n = case_.particles().field<scalar>("n");
    for (std::size_t i = 0; i < list_.particles(); ++i) {
      scalar s = 0;
      for (std::size_t k = list_.begin(i); k < list_.end(i); ++k) s += w_[k];
      n[i] = s;
    }
  }

  scalar stableDeltaT() const override {
    const scalar umax = maxSpeed();
    const scalar l0 = case_.particleSpacing();
    return umax > 0 ? case_.time().maxCourant() * l0 / umax : std::numeric_limits<scalar>::max();
  }

  scalar courantNumber() const override { return maxSpeed() * case_.time().deltaT() / case_.particleSpacing(); }

  std::size_t interactions() const override { return list_.pairs(); }

 private:
  scalar maxSpeed() const {
    scalar umax = 0;
    for (const auto& u : case_.particles().field<Vec3>("U")) umax = std::max(umax, u.norm());
    return umax;
  }
  Vec3 g_;
  scalar failAt_;
  std::unique_ptr<Kernel> kernel_;
  std::unique_ptr<NeighbourSearch> search_;
  NeighbourList list_;
  std::vector<scalar> w_;
};

SPUME_REGISTER(ParticleSolver, FallingParticles, "fallingParticles",
               "test solver: free fall under gravity, number density from the kernel")

}  // namespace Spume

SPUME_PLUGIN()
