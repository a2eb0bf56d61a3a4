// laplacian higherOrder (Khayyer & Gotoh 2010, Appl. Ocean Res. 32): the
// divergence of the kernel-derived gradient, for w = re/r - 1 in 2D:
//   <lap phi>_i = (1/n0) sum_j (phi_j - phi_i) re / r_ij^3.
// The 3D form of this derivation vanishes identically, so it is 2D only.
#include "MpsOptions.hpp"

namespace Spume {

class HigherOrderLaplacian final : public MpsLaplacian {
 public:
  explicit HigherOrderLaplacian(const Dictionary& d) : file_(d.file()), line_(d.line()) {}
  void coefficients(const MpsContext& c, std::vector<scalar>& a) const override {
    if (c.dim != 2) throw FatalIOError("laplacian higherOrder (Khayyer & Gotoh 2010) is for 2D cases", file_, line_);
    const auto& L = *c.list;
    const std::size_t n = L.pairs();
    a.resize(n);
    const scalar re = c.reL, rmin = 0.01 * c.l0;
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < n; ++k) {
      const scalar r = std::max(L.dist[k], rmin);
      a[k] = L.dist[k] < re ? re / (r * r * r) / c.n0L : 0;
    }
  }

 private:
  std::string file_;
  int line_;
};

SPUME_REGISTER(MpsLaplacian, HigherOrderLaplacian, "higherOrder",
               "(1/n0) sum (phi_j - phi_i) re/r^3 (Khayyer & Gotoh 2010, 2D)")

}  // namespace Spume
