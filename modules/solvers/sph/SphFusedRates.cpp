// The fused evaluations of the rates (SphPressureTerm.hpp), one for each pair
// of this plugin's viscosity and density-diffusion models. A new model of
// either family that gives a Term joins by a line here; without one it still
// works, through its own pass.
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

using ArtificialFourtakas = FusedRates<ArtificialViscosity, FourtakasDiffusion>;
using ArtificialMolteni = FusedRates<ArtificialViscosity, MolteniDiffusion>;
using ArtificialNone = FusedRates<ArtificialViscosity, NoDensityDiffusion>;
using LaminarFourtakas = FusedRates<LaminarViscosity, FourtakasDiffusion>;
using LaminarMolteni = FusedRates<LaminarViscosity, MolteniDiffusion>;
using LaminarNone = FusedRates<LaminarViscosity, NoDensityDiffusion>;

}  // namespace

SPUME_REGISTER(SphFusedRates, ArtificialFourtakas, "artificial+fourtakas", "one pass: pressure, viscosity, diffusion")
SPUME_REGISTER(SphFusedRates, ArtificialMolteni, "artificial+molteni", "one pass: pressure, viscosity, diffusion")
SPUME_REGISTER(SphFusedRates, ArtificialNone, "artificial+none", "one pass: pressure, viscosity")
SPUME_REGISTER(SphFusedRates, LaminarFourtakas, "laminar+fourtakas", "one pass: pressure, viscosity, diffusion")
SPUME_REGISTER(SphFusedRates, LaminarMolteni, "laminar+molteni", "one pass: pressure, viscosity, diffusion")
SPUME_REGISTER(SphFusedRates, LaminarNone, "laminar+none", "one pass: pressure, viscosity")

}  // namespace Spume
