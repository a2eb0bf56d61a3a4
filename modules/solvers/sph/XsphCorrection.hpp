#pragma once
// XSPH (Monaghan 1989, J. Comput. Phys. 82): particles move with their
// velocity smoothed over the neighbours,
//   dx_i/dt = u_i + epsilon sum_j m_j / rho_ij (u_j - u_i) W_ij,
// rho_ij the mean density; fluid neighbours only. Off by default.
#include <vector>

#include "SphContext.hpp"
#include "dictionary/Keyword.hpp"

namespace Spume {

class XsphCorrection {
 public:
  // `xsph off;`, `xsph on;` or `xsph { epsilon 0.5; }`; absent: off.
  static std::unique_ptr<XsphCorrection> New(const Dictionary& schemes);
  static inline const Keyword<scalar> epsilon{
      "xsph/epsilon", 0.5, "-", "xsph on | off | { epsilon 0.5; }: the smoothing of the position velocity",
      Range::above(0, 1)};
  explicit XsphCorrection(scalar epsilon) : epsilon_(epsilon) {}
  // dxdt[i] += the correction, for every fluid particle.
  void add(const SphContext& c, std::vector<Vec3>& dxdt) const;

 private:
  scalar epsilon_;
};

}  // namespace Spume
