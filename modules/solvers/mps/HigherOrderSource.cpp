// sourceTerm higherOrder (Khayyer & Gotoh 2009, Coastal Eng. 56, eq. 12
// there): the time derivative of the number density taken analytically from
// the kernel (NumberDensityRate.hpp) with the predicted velocity u*,
//   b_i = (rho / (n0 dt)) Dn*_i/Dt,
// positive where particles approach each other.
//
// Not stable on its own (issue 16): the source sees only the rate of the
// number density, never its error, so nothing brings n back to n0. The
// pressure equation's Laplacian (radius 3.1 l0) is not the product of this
// divergence (2.1 l0) and the gradient, so every step leaves a little of the
// compression that gravity drives at the floor; it accumulates. On the
// hydrostatic tank with periodic sides (no side walls) the largest n rises
// from 1.03 n0 to 1.12 n0 in 0.4 s and the run diverges at 0.46 s; with the
// tutorial's side walls it diverges at 0.44 s, first at the free-surface
// particle next to a wall: the wall particles beside and above it are in the
// pressure equation (their n is near n0, counting the wall's own layers)
// and carry 10-20 Pa where the fluid's surface particles hold p = 0, which
// pushes it off the wall with no number-density error to push it back.
// An eighth of the time step delays the divergence; neither the standard
// gradient, the higher-order Laplacian nor the plain number-density surface
// test removes it. Use it inside errorCompensated, or use numberDensity.
#include "MpsOptions.hpp"
#include "NumberDensityRate.hpp"

namespace Spume {

class HigherOrderSource final : public MpsSourceTerm {
 public:
  explicit HigherOrderSource(const Dictionary&) {}
  void rhs(const MpsContext& c, const std::vector<label>& row, Eigen::VectorXd& b) const override {
    const scalar k = c.rho / (c.n0N * c.dt);
    const std::size_t np = row.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < np; ++i)
      if (row[i] >= 0) b[row[i]] = k * numberDensityRate(c, *c.U, i);
  }
};

SPUME_REGISTER(MpsSourceTerm, HigherOrderSource, "higherOrder",
               "(rho/(n0 dt)) Dn*/Dt from the kernel derivative (Khayyer & Gotoh 2009)")

}  // namespace Spume
