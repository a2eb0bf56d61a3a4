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
  // The particles are grouped by type, in increasing type (the solver's
  // reordering keeps them so): type k is [first[k], first[k+1]). Then a run
  // of a row's entries within one group needs no look-up of their types.
  bool grouped = true;
  for (std::size_t i = 1; i < np && grouped; ++i) grouped = type[i] >= type[i - 1];
  std::vector<long> first(nt + 1, static_cast<long>(np));
  for (std::size_t i = np; i-- > 0;) first[static_cast<std::size_t>(type[i])] = static_cast<long>(i);
  for (std::size_t k = nt; k-- > 0;) first[k] = std::min(first[k], first[k + 1]);
  // Calls f(k, q0, q1, min, max) for each run [q0, q1) of entries q of the
  // rows [r0, r1) that share the type k of their j, with the run's smallest
  // and largest j.
  const auto runs = [&](std::size_t r0, std::size_t r1, auto&& f) {
    for (std::size_t q = off[r0]; q < off[r1];) {
      const std::size_t q0 = q;
      long mn = jp[q], mx = jp[q];
      const std::size_t k = static_cast<std::size_t>(type[static_cast<std::size_t>(jp[q])]);
      if (grouped) {
        const long gs = first[k], ge = first[k + 1];
        for (++q; q < off[r1] && jp[q] >= gs && jp[q] < ge; ++q) {
          mn = std::min<long>(mn, jp[q]);
          mx = std::max<long>(mx, jp[q]);
        }
      } else {
        ++q;
      }
      f(k, q0, q, mn, mx);
    }
  };
  // The windows: every index a block's rows and their neighbours reach.
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t b = 0; b < nb; ++b) {
    long* lo = out.lo.data() + b * nt;
    long* hi = out.hi.data() + b * nt;
    const auto reach = [&](std::size_t k, long mn, long mx) {
      lo[k] = std::min(lo[k], mn);
      hi[k] = std::max(hi[k], mx + 1);
    };
    for (std::size_t i = out.rows[b]; i < out.rows[b + 1]; ++i)
      if (off[i] < off[i + 1]) reach(static_cast<std::size_t>(type[i]), static_cast<long>(i), static_cast<long>(i));
    runs(out.rows[b], out.rows[b + 1],
         [&](std::size_t k, std::size_t, std::size_t, long mn, long mx) { reach(k, mn, mx); });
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
  detail::resizeWithHeadroom(out.slot, half.pairs());
  label* slot = out.slot.data();
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t b = 0; b < nb; ++b) {
    const long* sh = out.shifts(b);
    runs(out.rows[b], out.rows[b + 1], [&](std::size_t k, std::size_t q0, std::size_t q1, long, long) {
      const long s = sh[k];
      for (std::size_t q = q0; q < q1; ++q) slot[q] = static_cast<label>(jp[q] + s);
    });
  }
}

}  // namespace Spume
