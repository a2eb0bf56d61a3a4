#pragma once
// densityDiffusion none: the plain continuity equation.
#include "SphOptions.hpp"
#include "SphPairLoop.hpp"

namespace Spume {

class NoDensityDiffusion final : public SphDensityDiffusion {
 public:
  // Its name in the registry (NoDensityDiffusion.cpp) and in the fused evaluations.
  static constexpr const char* registeredName = "none";
  explicit NoDensityDiffusion(const Dictionary&) {}
  // A term that adds nothing: fused evaluations without diffusion.
  struct Term {
    template <int D, class T>
    void pair(const SphSideT<T>&, const SphSideT<T>&, const SphPairT<T>&, SphSumsT<T>&, SphSumsT<T>&) const {}
  };
  Term term(const SphContext&) const { return {}; }
  void add(const SphContext&, std::vector<scalar>&) const override {}
};

}  // namespace Spume
