#pragma once
// XSPH (Monaghan 1989, J. Comput. Phys. 82): particles move with their
// velocity smoothed over the neighbours,
//   dx_i/dt = u_i + epsilon sum_j m_j / rho_ij (u_j - u_i) W_ij,
// rho_ij the mean density; fluid neighbours only. Off by default.
#include <vector>

#include "SphContext.hpp"
#include "dictionary/Dictionary.hpp"

namespace Spume {

class XsphCorrection {
 public:
  // `xsph off;`, `xsph on;` or `xsph { epsilon 0.5; }`; absent: off.
  static std::unique_ptr<XsphCorrection> New(const Dictionary& schemes);
  explicit XsphCorrection(scalar epsilon) : epsilon_(epsilon) {}
  scalar epsilon() const { return epsilon_; }
  // dxdt[i] += the correction, for every fluid particle.
  void add(const SphContext& c, std::vector<Vec3>& dxdt) const;

 private:
  scalar epsilon_;
};

}  // namespace Spume
