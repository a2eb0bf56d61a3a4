#include "XsphCorrection.hpp"

#include <memory>

#include "SphPairLoop.hpp"
#include "core/error.hpp"
#include "dictionary/Keyword.hpp"

namespace Spume {

namespace {

struct XsphTerm {
  const SphContext& c;
  scalar em;
  const scalar* U;
  const scalar* rho;
  const label* type;
  Vec3* dxdt;
  bool wants(std::size_t i) const { return c.isFluid(i); }
  bool needsW() const { return true; }
  template <int D>
  void row(const SphRow& r) {
    const std::size_t i = r.i;
    const label fluid = c.fluid;
    const scalar ux = U[3 * i], uy = U[3 * i + 1], uz = U[3 * i + 2], rhoi = rho[i];
    scalar sx = 0, sy = 0, sz = 0;
#pragma omp simd reduction(+ : sx, sy, sz)
    for (std::size_t q = 0; q < r.n; ++q) {
      const label j = r.j[q];
      const scalar s = type[j] == fluid ? 2 * r.w[q] / (rhoi + rho[j]) : 0;
      sx += s * (U[3 * j] - ux);
      sy += s * (U[3 * j + 1] - uy);
      if constexpr (D == 3) sz += s * (U[3 * j + 2] - uz);
    }
    dxdt[i] += em * Vec3(sx, sy, sz);
  }
};

}  // namespace

std::unique_ptr<XsphCorrection> XsphCorrection::New(const Dictionary& schemes) {
  const Entry* e = schemes.findEntry("xsph");
  if (!e) return nullptr;
  // epsilon's name is scoped ("xsph/epsilon"): read from schemes, it is the
  // default for `xsph on;` and the entry of `xsph { epsilon ...; }`.
  if (!e->isDict() && !Dictionary::convert<bool>(*e)) return nullptr;
  return std::make_unique<XsphCorrection>(epsilon.read(schemes));
}

void XsphCorrection::add(const SphContext& c, std::vector<Vec3>& dxdt) const {
  XsphTerm t{c, epsilon_ * c.mass, c.U->data()->data(), c.rho->data(), c.type->data(), dxdt.data()};
  forEachRow(c, t);
}

}  // namespace Spume
