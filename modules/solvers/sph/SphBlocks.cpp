#include "SphBlocks.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace Spume {

void buildSphBlocks(const PairIndex& half, const std::vector<std::size_t>& work, const std::vector<label>& type,
                    SphBlocks& out) {
  const std::size_t np = half.particles();
  label maxType = 0;
  for (std::size_t i = 0; i < np; ++i) maxType = std::max(maxType, type[i]);
  const std::size_t nt = static_cast<std::size_t>(maxType) + 1;
  out.types = static_cast<int>(nt);
  // About 400 pairs a block at least: a block has a fixed cost (its windows,
  // its share of the reduction).
  const std::size_t nb = std::clamp<std::size_t>(half.pairs() / 400, 1, sphMaxBlocks);
  out.rows.resize(nb + 1);
  for (std::size_t b = 0; b < nb; ++b) out.rows[b] = detail::rowBlock(work.data(), np, b, nb).first;
  out.rows[nb] = np;
  out.lo.assign(nb * nt, std::numeric_limits<long>::max());
  out.hi.assign(nb * nt, std::numeric_limits<long>::min());
  out.shift.assign(nb * nt, 0);
  const std::size_t* off = half.offsets.data();
  const label* jp = half.j.data();
  // The windows: every index a block's rows and their neighbours reach.
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t b = 0; b < nb; ++b) {
    long* lo = out.lo.data() + b * nt;
    long* hi = out.hi.data() + b * nt;
    const auto reach = [&](std::size_t i) {
      const std::size_t k = static_cast<std::size_t>(type[i]);
      lo[k] = std::min(lo[k], static_cast<long>(i));
      hi[k] = std::max(hi[k], static_cast<long>(i) + 1);
    };
    for (std::size_t i = out.rows[b]; i < out.rows[b + 1]; ++i) {
      if (off[i] == off[i + 1]) continue;
      reach(i);
      for (std::size_t q = off[i]; q < off[i + 1]; ++q) reach(static_cast<std::size_t>(jp[q]));
    }
  }
  // The slots: windows side by side, block after block.
  out.offset.resize(nb + 1);
  std::size_t s = 0;
  for (std::size_t b = 0; b < nb; ++b) {
    out.offset[b] = s;
    for (std::size_t k = 0; k < nt; ++k) {
      long& lo = out.lo[b * nt + k];
      long& hi = out.hi[b * nt + k];
      if (lo > hi) lo = hi = 0;  // reaches no particle of type k
      out.shift[b * nt + k] = static_cast<long>(s) - lo;
      s += static_cast<std::size_t>(hi - lo);
    }
  }
  out.offset[nb] = s;
  if (s > static_cast<std::size_t>(std::numeric_limits<label>::max()))
    throw std::length_error("wcsph: too many particles for the pair blocks' slot numbers");
  out.slot.resize(half.pairs());
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t b = 0; b < nb; ++b) {
    const long* sh = out.shifts(b);
    for (std::size_t q = off[out.rows[b]]; q < off[out.rows[b + 1]]; ++q)
      out.slot[q] = static_cast<label>(jp[q] + sh[type[static_cast<std::size_t>(jp[q])]]);
  }
}

}  // namespace Spume
