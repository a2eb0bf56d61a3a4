#pragma once
// The pair loop shared by the MPS gradients that subtract the local minimum
// pressure pmin_i (over i and its fluid and wall neighbours in the gradient
// radius): grad p_i = (d/n0) sum_j term(p_i, p_j, pmin_i) r_ij / |r_ij|^2 w_ij.
// The gradient classes differ only in `term`, which is inlined.
#include <algorithm>

#include "MpsContext.hpp"

namespace Spume {

template <class Term>
void localMinimumGradient(const MpsContext& c, const std::vector<scalar>& p, std::vector<Vec3>& grad, Term term) {
  const auto& L = *c.list;
  const auto& w = *c.wG;
  const auto& type = *c.type;
  const std::size_t np = p.size();
  grad.resize(np);
  const scalar scale = c.dim / c.n0G;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < np; ++i) {
    grad[i].setZero();
    if (type[i] != c.fluid) continue;
    scalar pmin = p[i];
    for (std::size_t k = L.begin(i); k < L.end(i); ++k)
      if (w[k] > 0 && type[L.j[k]] != c.dummy) pmin = std::min(pmin, p[L.j[k]]);
    Vec3 g = Vec3::Zero();
    for (std::size_t k = L.begin(i); k < L.end(i); ++k) {
      const label j = L.j[k];
      const scalar r = L.dist[k];
      if (w[k] == 0 || r <= 0 || type[j] == c.dummy) continue;
      g += term(p[i], p[j], pmin) / (r * r) * w[k] * L.rij[k];
    }
    grad[i] = scale * g;
  }
}

}  // namespace Spume
