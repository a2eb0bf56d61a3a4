#pragma once
// densityDiffusion none: the plain continuity equation.
#include "SphOptions.hpp"
#include "SphPairLoop.hpp"

namespace Spume {

class NoDensityDiffusion final : public SphDensityDiffusion {
 public:
  explicit NoDensityDiffusion(const Dictionary&) {}
  // A term that adds nothing: fused evaluations without diffusion.
  struct Term {
    struct I {};
    I load(std::size_t) const { return {}; }
    template <int D>
    void pair(const I&, const SphPair&, SphSums&, SphSums&) const {}
  };
  Term term(const SphContext&) const { return {}; }
  void add(const SphContext&, std::vector<scalar>&) const override {}
};

}  // namespace Spume
