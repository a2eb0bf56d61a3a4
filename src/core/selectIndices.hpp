#pragma once
// The indices i in [0, n) for which keep(i) holds, in increasing order: a
// pass over all particles that picks the few a function object needs (the
// particles near its probes, the fluid along the floor). The threads take
// contiguous parts, each written without a branch (an index stored for every
// i, the count moved on only where keep holds), and the parts are then moved
// together in order, so the result is the one a single thread would give.
// Called outside a parallel region.
#include <omp.h>

#include <cstddef>
#include <cstring>
#include <vector>

#include "core/types.hpp"

namespace Spume {

// Returns the count m; out[0..m) holds the indices (out is resized to n + 1,
// its scratch).
template <class Keep>
std::size_t selectIndices(std::size_t n, std::vector<label>& out, const Keep& keep) {
  out.resize(n + 1);
  label* o = out.data();
  static thread_local std::vector<std::size_t> counts;
  counts.assign(static_cast<std::size_t>(omp_get_max_threads()) + 1, 0);
  std::size_t* count = counts.data();
  std::size_t total = 0;
#pragma omp parallel
  {
    const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t nt = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t b = n * t / nt, e = n * (t + 1) / nt;
    std::size_t c = b;
    for (std::size_t i = b; i < e; ++i) {
      o[c] = static_cast<label>(i);
      c += keep(i) ? 1 : 0;
    }
    count[t] = c - b;
#pragma omp barrier
#pragma omp single
    {
      // Part t starts at n t / nt; moved left, in order, behind the others.
      for (std::size_t k = 0; k < nt; ++k) {
        const std::size_t from = n * k / nt;
        if (from != total) std::memmove(o + total, o + from, count[k] * sizeof(label));
        total += count[k];
      }
    }
  }
  return total;
}

}  // namespace Spume
