#pragma once
// Kernel interface. A kernel is a radial function w(r) with compact support
// radius(). Plugins fill the weights (and gradients, where the kernel has one)
// of a whole neighbour list in one call: no virtual call per pair.
//
// Sign convention: gradients() stores grad_i W(|x_i - x_j|)
//   = w'(r) (x_i - x_j) / r = -w'(r) r_ij / r,  with r_ij = x_j - x_i.
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "core/simd.hpp"
#include "particles/NeighbourList.hpp"
#include "registry/RunTimeSelectionTable.hpp"

namespace Spume {

class Kernel {
 public:
  static constexpr const char* familyName = "kernel";
  static constexpr const char* pluginName = "kernels";
  // (coefficients dictionary, dimension, particle spacing l0)
  using Table = RunTimeSelectionTable<Kernel, const Dictionary&, int, scalar>;

  // Select by the `type` entry of `dict`; the kernel reads its other entries.
  static std::unique_ptr<Kernel> New(const Dictionary& dict, int dimension, scalar l0);

  Kernel(int dimension, scalar l0) : dim_(dimension), l0_(l0) {}
  virtual ~Kernel() = default;

  int dimension() const { return dim_; }
  scalar spacing() const { return l0_; }
  // Support radius (absolute length): w(r) = 0 for r >= radius().
  scalar radius() const { return radius_; }

  // Single evaluations, for set-up and tests; hot loops use the list calls.
  virtual scalar w(scalar r) const = 0;
  virtual scalar dwdr(scalar r) const = 0;
  // False for kernels (like MPS's re/r - 1) used without a gradient.
  virtual bool hasGradient() const { return true; }

  virtual void weights(const NeighbourList& list, std::vector<scalar>& w) const = 0;
  virtual void gradients(const NeighbourList& list, std::vector<Vec3>& gradW) const = 0;
  // From n squared distances r2[k]: w[k] = w(r) and f[k] = w'(r)/r, both 0
  // beyond the support; at r = 0, f is 0 or its limit (grad_i W = f x_ij
  // vanishes either way). w may be null. For pair loops that gather a row
  // of neighbours into local arrays: one virtual call per row.
  virtual void values(const scalar* r2, std::size_t n, scalar* w, scalar* f) const = 0;
  // f[k] = w'(r)/r in single precision, for pair loops that compute in it
  // (wcsph's pairPrecision single). By default through values() in double,
  // a few at a time; KernelBase runs a kernel's own row call in floats.
  virtual void valuesF(const float* r2, std::size_t n, float* f) const {
    constexpr std::size_t chunk = 64;
    scalar d[chunk], g[chunk];
    for (std::size_t k0 = 0; k0 < n; k0 += chunk) {
      const std::size_t m = std::min(chunk, n - k0);
      for (std::size_t k = 0; k < m; ++k) d[k] = r2[k0 + k];
      values(d, m, nullptr, g);
      for (std::size_t k = 0; k < m; ++k) f[k0 + k] = static_cast<float>(g[k]);
    }
  }

 protected:
  int dim_;
  scalar l0_;
  scalar radius_ = 0;
};

// Fills the list calls from an inline wImpl/dwdrImpl of the concrete kernel,
// so the pair loop is compiled once per kernel, with OpenMP.
template <class Derived>
class KernelBase : public Kernel {
 public:
  using Kernel::Kernel;
  scalar w(scalar r) const override { return self().wImpl(r); }
  scalar dwdr(scalar r) const override { return self().dwdrImpl(r); }
  void weights(const NeighbourList& list, std::vector<scalar>& out) const override {
    const std::size_t n = list.pairs();
    out.resize(n);
    const scalar* d = list.dist.data();
    scalar* o = out.data();
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < n; ++k) o[k] = self().wImpl(d[k]);
  }
  void gradients(const NeighbourList& list, std::vector<Vec3>& out) const override {
    const std::size_t n = list.pairs();
    out.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < n; ++k) {
      const scalar r = list.dist[k];
      out[k] = r > 0 ? Vec3(-self().dwdrImpl(r) / r * list.rij[k]) : Vec3::Zero();
    }
  }
  // A kernel may give the row call as a branch-free loop of its own,
  //   template <class T>
  //   [[gnu::always_inline]] void rowValues(const T* r2, std::size_t n, T* w, T* f) const;
  // (public; T double, and float for valuesF), which the compiler
  // vectorises; it then runs in an AVX-512 build too where the CPU has that
  // (core/simd.hpp). Otherwise the row is the single evaluations one by one.
  void valuesF(const float* r2, std::size_t n, float* f) const override {
    if constexpr (requires { self().rowValues(r2, n, f, f); }) {
#ifdef SPUME_AVX512_BUILD
      if (useAvx512()) return valuesFAvx512(r2, n, f);
#endif
      self().rowValues(r2, n, static_cast<float*>(nullptr), f);
    } else {
      Kernel::valuesF(r2, n, f);
    }
  }
  void values(const scalar* r2, std::size_t n, scalar* w, scalar* f) const override {
    if constexpr (requires { self().rowValues(r2, n, w, f); }) {
#ifdef SPUME_AVX512_BUILD
      if (useAvx512()) return valuesAvx512(r2, n, w, f);
#endif
      self().rowValues(r2, n, w, f);
    } else {
      if (w)
        for (std::size_t k = 0; k < n; ++k) w[k] = self().wImpl(std::sqrt(r2[k]));
      for (std::size_t k = 0; k < n; ++k) {
        const scalar r = std::sqrt(r2[k]);
        f[k] = r > 0 ? dwdrOverR(r) : 0;
      }
    }
  }

 private:
  SPUME_AVX512_TARGET void valuesAvx512(const scalar* r2, std::size_t n, scalar* w, scalar* f) const {
    if constexpr (requires { self().rowValues(r2, n, w, f); }) self().rowValues(r2, n, w, f);
  }
  SPUME_AVX512_TARGET void valuesFAvx512(const float* r2, std::size_t n, float* f) const {
    if constexpr (requires { self().rowValues(r2, n, f, f); }) self().rowValues(r2, n, static_cast<float*>(nullptr), f);
  }
  const Derived& self() const { return static_cast<const Derived&>(*this); }
  // w'(r)/r: a kernel may give it without the division (fImpl).
  scalar dwdrOverR(scalar r) const {
    if constexpr (requires { self().fImpl(r); })
      return self().fImpl(r);
    else
      return self().dwdrImpl(r) / r;
  }
};

// Sums of a kernel over a perfect square (2D) or cubic (3D) lattice of the
// kernel's spacing around one lattice point (excluding it unless includeSelf):
// the MPS constants n0 = sum w, lambda = sum w r^2 / sum w, and the number of
// lattice points with 0 < r < radius.
struct LatticeSums {
  scalar n0 = 0;
  scalar lambda = 0;
  long neighbours = 0;
  scalar volumeSum = 0;             // sum of l0^d w over the lattice, self included (1 for an SPH kernel)
  Vec3 firstMoment = Vec3::Zero();  // sum of l0^d w r_ij, self included (0 by symmetry)
};
LatticeSums latticeSums(const Kernel& kernel);

}  // namespace Spume
