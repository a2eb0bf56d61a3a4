#include "SphBlocks.hpp"

#include <omp.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace Spume {

void buildSphBlocks(const PairIndex& half, const std::vector<label>& type, label fluid, SphBlocks& out) {
  const std::size_t np = half.particles();
  // The fluid rows before each row.
  std::vector<std::size_t>& work = out.work;
  work.resize(np + 1);
  work[0] = 0;
  for (std::size_t i = 0; i < np; ++i) work[i + 1] = work[i] + (type[i] == fluid);
  // About 64 fluid rows a block at least: a block has a fixed cost (its
  // slots, its share of the reduction).
  const std::size_t nb = std::clamp<std::size_t>(work[np] / 64, 1, sphMaxBlocks);
  out.rows.resize(nb + 1);
  for (std::size_t b = 0; b < nb; ++b) out.rows[b] = detail::rowBlock(work.data(), np, b, nb).first;
  out.rows[nb] = np;
  const std::size_t* off = half.offsets.data();
  const label* jp = half.j.data();
  detail::resizeWithHeadroom(out.slot, half.pairs());
  out.rowSlot.assign(np, -1);
  label* slot = out.slot.data();
  label* rowSlot = out.rowSlot.data();
  // Each block numbers the particles it reaches as it first reaches them
  // (its rows' own particles first, then their neighbours), into the
  // particles of its slots; a thread marks what a block reached with the
  // block's number.
  std::vector<std::vector<label>>& reached = out.reached;
  reached.resize(nb);
  std::vector<std::size_t> count(nb, 0);
#pragma omp parallel
  {
    static thread_local std::vector<label> mark, local;
    mark.assign(np, -1);
    local.resize(np);
#pragma omp for schedule(dynamic, 1)
    for (std::size_t b = 0; b < nb; ++b) {
      std::vector<label>& who = reached[b];
      who.clear();
      const label tag = static_cast<label>(b);
      const auto at = [&](label k) {
        if (mark[k] != tag) {
          mark[k] = tag;
          local[k] = static_cast<label>(who.size());
          who.push_back(k);
        }
        return local[k];
      };
      for (std::size_t i = out.rows[b]; i < out.rows[b + 1]; ++i)
        if (off[i] < off[i + 1]) rowSlot[i] = at(static_cast<label>(i));
      for (std::size_t q = off[out.rows[b]]; q < off[out.rows[b + 1]]; ++q) slot[q] = at(jp[q]);
      count[b] = who.size();
    }
  }
  out.offset.resize(nb + 1);
  std::size_t s = 0;
  for (std::size_t b = 0; b < nb; ++b) {
    out.offset[b] = s;
    s += count[b];
  }
  out.offset[nb] = s;
  if (s > static_cast<std::size_t>(std::numeric_limits<label>::max()))
    throw std::length_error("wcsph: too many pair sums for the blocks' slot numbers");
  detail::resizeWithHeadroom(out.owner, s);
  // Block-local numbers to slots of the shared buffer.
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t b = 0; b < nb; ++b) {
    const label base = static_cast<label>(out.offset[b]);
    std::copy(reached[b].begin(), reached[b].end(), out.owner.begin() + static_cast<long>(out.offset[b]));
    for (std::size_t i = out.rows[b]; i < out.rows[b + 1]; ++i)
      if (rowSlot[i] >= 0) rowSlot[i] += base;
    for (std::size_t q = off[out.rows[b]]; q < off[out.rows[b + 1]]; ++q) slot[q] += base;
  }
}

}  // namespace Spume
