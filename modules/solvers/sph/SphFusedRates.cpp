// The fused evaluations of the rates (SphPressureTerm.hpp), one for each pair
// of this plugin's viscosity and density-diffusion models, generated from the
// two lists below. A new model of either family that gives a Term joins its
// list; without one it still works, through its own pass, and a force of
// another plugin joins the pass as a pair term (SphPairTerm.hpp) instead.
#include "ArtificialViscosity.hpp"
#include "FourtakasDiffusion.hpp"
#include "LaminarViscosity.hpp"
#include "MolteniDiffusion.hpp"
#include "NoDensityDiffusion.hpp"
#include "SphPressureTerm.hpp"

namespace Spume {

namespace {

template <class Viscosity, class Diffusion>
class FusedRates final : public SphFusedRates {
 public:
  FusedRates(const SphViscosity& v, const SphDensityDiffusion& d)
      : v_(dynamic_cast<const Viscosity&>(v)), d_(dynamic_cast<const Diffusion&>(d)) {}
  SphPassResult evaluate(const SphContext& c, const PressureContinuityTerm& own, std::vector<Vec3>& dUdt,
                         std::vector<scalar>& drhodt) const override {
    return forEachPair(c, SphSumsTo::set, dUdt, drhodt, own, v_.term(c), d_.term(c));
  }

 private:
  const Viscosity& v_;
  const Diffusion& d_;
};

template <class... T>
struct Models {};

// This plugin's models of each family with a pair term: every viscosity with
// every density diffusion is one fused evaluation, registered as
// "viscosity+densityDiffusion" under the names the models are registered by.
using Viscosities = Models<ArtificialViscosity, LaminarViscosity>;
using Diffusions = Models<FourtakasDiffusion, MolteniDiffusion, NoDensityDiffusion>;

template <class V, class... D>
void registerWith(Models<D...>) {
  (SphFusedRates::Table::add<FusedRates<V, D>>(std::string(V::registeredName) + "+" + D::registeredName,
                                               "one pass: pressure, viscosity, density diffusion"),
   ...);
}
template <class... V, class... D>
bool registerAll(Models<V...>, Models<D...> d) {
  (registerWith<V>(d), ...);
  return true;
}
[[maybe_unused]] const bool registered = registerAll(Viscosities{}, Diffusions{});

}  // namespace

}  // namespace Spume
