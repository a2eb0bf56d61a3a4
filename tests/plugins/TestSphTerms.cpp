// Pair terms that a third party adds to wcsph without editing
// modules/solvers/sph: built against the solver's public family headers
// (the sphSolverHeaders interface target), loaded through `libs`.
//   pairTerms
//   {
//       gradient { type testColourGradient; }          // whole rows
//       push     { type testColourForce; strength 50; } // pairs, in the pass
//   }
// Both read the particle field `colour`, which the force adds (c = x at the
// start, then carried with the particles):
//   testColourGradient  colourGradient_i = sum_j V_j (c_j - c_i) grad_i W_ij
//                       over whole rows, a field of its own, written;
//   testColourForce     a_i = strength sum_j V_j (c_j - c_i) grad_i W_ij,
//                       V = m / rho: an acceleration of `strength` along x
//                       where the kernel's support is full.
#include <cmath>

#include "SphPairTerm.hpp"
#include "dictionary/Keyword.hpp"
#include "registry/PluginLoader.hpp"

SPUME_PLUGIN()

namespace Spume {

namespace {
void addColour(ParticleSet& p) {
  if (p.hasField("colour")) return;
  auto& c = p.addField<scalar>("colour", 0);
  for (std::size_t i = 0; i < p.size(); ++i) c[i] = p.positions()[i].x();
}
}  // namespace

class TestColourForce final : public SphPairTerm {
 public:
  static inline const Keyword<scalar> strength{"strength", 1, "m/s^2", "acceleration per unit colour gradient"};
  explicit TestColourForce(const Dictionary& d) : k_(strength.read(d)) {}
  static std::vector<KeywordInfo> keywords() { return {strength.info()}; }
  Adds adds() const override { return {true, false}; }
  std::vector<std::string> reads() const override { return {"colour", "rho"}; }
  std::vector<std::string> stateFields() const override { return {"colour"}; }
  void initialise(const SphContext&, ParticleSet& p) override { addColour(p); }
  void prepare(const SphContext&, ParticleSet& p) override { colour_ = p.field<scalar>("colour").data(); }
  void pairs(const SphContext& c, const SphPairChunk& r, SphTermSum& si, SphTermSum* sj) const override {
    const scalar* rho = c.rho->data();
    const scalar ci = colour_[r.i], vi = c.mass / rho[r.i];
    for (std::size_t q = 0; q < r.n; ++q) {
      const label j = r.j[q];
      const scalar d = k_ * (colour_[j] - ci) * r.f[q];
      const scalar vj = c.mass / rho[j];
      si.ax += vj * d * r.dx[q];
      si.ay += vj * d * r.dy[q];
      sj[q].ax += vi * d * r.dx[q];
      sj[q].ay += vi * d * r.dy[q];
      if (r.dz) {
        si.az += vj * d * r.dz[q];
        sj[q].az += vi * d * r.dz[q];
      }
    }
  }

 private:
  scalar k_;
  const scalar* colour_ = nullptr;
};

class TestColourGradient final : public SphPairTerm {
 public:
  explicit TestColourGradient(const Dictionary&) {}
  Adds adds() const override { return {false, false}; }
  std::vector<std::string> reads() const override { return {"colour", "rho"}; }
  std::vector<std::string> stateFields() const override { return {"colourGradient"}; }
  void initialise(const SphContext&, ParticleSet& p) override {
    addColour(p);
    p.addField<Vec3>("colourGradient", Vec3::Zero());
  }
  void prepare(const SphContext&, ParticleSet& p) override {
    colour_ = p.field<scalar>("colour").data();
    gradient_ = p.field<Vec3>("colourGradient").data();
  }
  bool wantsRows() const override { return true; }
  void rows(const SphContext& c, const SphPairChunk& r) override {
    const scalar* rho = c.rho->data();
    Vec3 g = Vec3::Zero();
    for (std::size_t q = 0; q < r.n; ++q) {
      const label j = r.j[q];
      const scalar s = c.mass / rho[j] * (colour_[j] - colour_[r.i]) * r.f[q];
      g += s * Vec3(r.dx[q], r.dy[q], r.dz ? r.dz[q] : 0);
    }
    gradient_[r.i] = g;
  }
  void pairs(const SphContext&, const SphPairChunk&, SphTermSum&, SphTermSum*) const override {}

 private:
  const scalar* colour_ = nullptr;
  Vec3* gradient_ = nullptr;
};

SPUME_REGISTER(SphPairTerm, TestColourForce, "testColourForce", "test: a force along a colour gradient")
SPUME_REGISTER(SphPairTerm, TestColourGradient, "testColourGradient", "test: the colour gradient over whole rows")

}  // namespace Spume
