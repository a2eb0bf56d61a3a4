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
  out.fluidBegin = static_cast<std::size_t>(std::upper_bound(work.begin(), work.end(), 0) - work.begin()) - 1;
  out.fluidEnd = static_cast<std::size_t>(std::lower_bound(work.begin(), work.end(), work[np]) - work.begin());
  if (work[np] == 0) out.fluidBegin = out.fluidEnd = np;
  const std::size_t* off = half.offsets.data();
  const label* jp = half.j.data();
  detail::resizeWithHeadroom(out.slot, half.pairs());
  out.rowSlot.assign(np, -1);
  label* slot = out.slot.data();
  label* rowSlot = out.rowSlot.data();
  // Each block marks the particles it reaches (its rows' own and their
  // neighbours) and numbers them in increasing index, so that its slots lie
  // in the order of the particles (neighbours near in the numbering are near
  // in the buffer). A thread marks with the block's number.
  std::vector<std::vector<label>>& reached = out.reached;
  reached.resize(nb);
#pragma omp parallel
  {
    static thread_local std::vector<label> mark;
    mark.assign(np, -1);
#pragma omp for schedule(dynamic, 1)
    for (std::size_t b = 0; b < nb; ++b) {
      // Filled through a vector of the thread's own (its storage swapped in
      // and out): the vectors of neighbouring blocks share cache lines, and
      // two threads growing them would fight over those lines at every
      // push_back.
      std::vector<label> who;
      who.swap(reached[b]);
      who.clear();
      const label tag = static_cast<label>(b);
      const auto reach = [&](label k) {
        if (mark[k] != tag) {
          mark[k] = tag;
          who.push_back(k);
        }
      };
      for (std::size_t i = out.rows[b]; i < out.rows[b + 1]; ++i)
        if (off[i] < off[i + 1]) reach(static_cast<label>(i));
      for (std::size_t q = off[out.rows[b]]; q < off[out.rows[b + 1]]; ++q) reach(jp[q]);
      std::sort(who.begin(), who.end());
      who.swap(reached[b]);
    }
  }
  out.offset.resize(nb + 1);
  std::size_t s = 0;
  for (std::size_t b = 0; b < nb; ++b) {
    out.offset[b] = s;
    s += reached[b].size() + sphSpareSlots;
  }
  out.offset[nb] = s;
  if (s > static_cast<std::size_t>(std::numeric_limits<label>::max())) {
    throw std::length_error("wcsph: too many pair sums for the blocks' slot numbers");
  }
  // The slots of each entry and row.
#pragma omp parallel
  {
    static thread_local std::vector<label> local;
    local.resize(np);
#pragma omp for schedule(dynamic, 1)
    for (std::size_t b = 0; b < nb; ++b) {
      const std::vector<label>& who = reached[b];
      const label base = static_cast<label>(out.offset[b]);
      for (std::size_t k = 0; k < who.size(); ++k)
        local[static_cast<std::size_t>(who[k])] = base + static_cast<label>(k);
      for (std::size_t i = out.rows[b]; i < out.rows[b + 1]; ++i)
        if (off[i] < off[i + 1]) rowSlot[i] = local[i];
      for (std::size_t q = off[out.rows[b]]; q < off[out.rows[b + 1]]; ++q)
        slot[q] = local[static_cast<std::size_t>(jp[q])];
    }
  }
  // Each particle's slots, in block order.
  std::vector<std::size_t>& cover = out.coverStart;
  cover.assign(np + 1, 0);
  for (std::size_t b = 0; b < nb; ++b)
    for (const label k : reached[b]) ++cover[static_cast<std::size_t>(k) + 1];
  for (std::size_t i = 0; i < np; ++i) cover[i + 1] += cover[i];
  detail::resizeWithHeadroom(out.cover, s);
  std::vector<std::size_t>& fill = out.work;  // the fluid rows are no longer needed
  fill.assign(cover.begin(), cover.end() - 1);
  for (std::size_t b = 0; b < nb; ++b) {
    const label base = static_cast<label>(out.offset[b]);
    for (std::size_t k = 0; k < reached[b].size(); ++k)
      out.cover[fill[static_cast<std::size_t>(reached[b][k])]++] = base + static_cast<label>(k);
  }
}

SphParticleRanges sphThreadRanges(const SphPairLoopState* loop, std::size_t t, std::size_t n, std::size_t np) {
  if (!loop || !loop->blocks) return {{{np * t / n, np * (t + 1) / n}, {np, np}, {np, np}}};
  return loop->blocks->share(t, n, np);
}

}  // namespace Spume
