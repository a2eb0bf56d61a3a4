// sourceTerm higherOrder (Khayyer & Gotoh 2009, Coastal Eng. J. 51): the
// time derivative of the number density taken analytically from the kernel,
//   Dn_i/Dt = sum_j dw/dr (r_ij . u_ij) / r_ij = -sum_j re/r^3 (r_ij . u_ij),
//   b_i = (rho / (n0 dt)) Dn*_i/Dt         (w = re/r - 1, u* predicted),
// positive where particles approach each other (r_ij . u_ij < 0).
#include "MpsOptions.hpp"

namespace Spume {

class HigherOrderSource final : public MpsSourceTerm {
 public:
  explicit HigherOrderSource(const Dictionary&) {}
  void rhs(const MpsContext& c, const std::vector<label>& row, Eigen::VectorXd& b) const override {
    const auto& L = *c.list;
    const auto& U = *c.U;
    const auto& type = *c.type;
    const scalar re = c.reN, rmin = 0.01 * c.l0;
    const std::size_t np = row.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < np; ++i) {
      if (row[i] < 0) continue;
      scalar dndt = 0;
      for (std::size_t k = L.begin(i); k < L.end(i); ++k) {
        const scalar r = std::max(L.dist[k], rmin);
        if (L.dist[k] >= re || type[L.j[k]] == c.dummy) continue;
        // dw/dr = -re/r^2; d r_ij/dt = (r_ij . u_ij) / r
        dndt += -re / (r * r * r) * L.rij[k].dot(U[L.j[k]] - U[i]);
      }
      b[row[i]] = c.rho / (c.n0N * c.dt) * dndt;
    }
  }
};

SPUME_REGISTER(MpsSourceTerm, HigherOrderSource, "higherOrder",
               "(rho/(n0 dt)) Dn*/Dt from the kernel derivative (Khayyer & Gotoh 2009)")

}  // namespace Spume
