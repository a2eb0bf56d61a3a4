#pragma once
// The particle state that forEachPair's terms read (SphSideT, SphPairLoop.hpp),
// declared once: what each slot of a particle's record holds (SphLayout).
// Every build packs and unpacks its records from this declaration: the scalar
// rows read records of doubles one at a time, the AVX-512 rows eight records
// of doubles or sixteen of floats, transposed into lanes (SphPairSimd.hpp,
// SphPairSingle.hpp). A new field of SphSideT is a new SphSlot, a place in the
// layouts, its value in sphSlotValue and its place in SPUME_SPH_SIDE_FROM_SLOTS.
//
// Record A has eight slots; record B, in 3D only, the slots that do not fit
// (four doubles or eight floats, the unused ones zero). The fluid flag is the
// sign of the density (signedRho: rho for fluid, -rho for the rest; a density
// is never negative), so one slot gives both.
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include "SphContext.hpp"

namespace Spume {

// What a pair term sees of each particle (SphPairLoop.hpp): velocity,
// viscous velocity (walls: the wall model's), density, 1/rho, m p/rho^2,
// rho - rhoH (rhoH: the hydrostatic density a term gives, fourtakas; rho0
// where none does: small, so that single-precision lanes keep its
// differences), and 1 for fluid, 0 for the rest.
template <class T>
struct SphSideT {
  T ux, uy, uz, vx, vy, vz, rho, invRho, mpOverRho2, rhoE, fluid;
};

}  // namespace Spume

namespace Spume::detail {

enum class SphSlot { ux, uy, uz, vx, vy, vz, signedRho, mpOverRho2, invRho, rhoE, zero };

template <int D>
struct SphLayout;
template <>
struct SphLayout<2> {
  using S = SphSlot;
  static constexpr std::array<SphSlot, 8> a{S::ux,        S::uy,         S::vx,     S::vy,
                                            S::signedRho, S::mpOverRho2, S::invRho, S::rhoE};
  static constexpr std::array<SphSlot, 0> b{};
};
template <>
struct SphLayout<3> {
  using S = SphSlot;
  static constexpr std::array<SphSlot, 8> a{S::ux, S::uy, S::uz, S::vx, S::vy, S::vz, S::signedRho, S::mpOverRho2};
  static constexpr std::array<SphSlot, 2> b{S::invRho, S::rhoE};
};

// Where slot S lies in record A or B of the layout, or -1.
template <int D, SphSlot S>
constexpr int slotInA() {
  for (std::size_t i = 0; i < SphLayout<D>::a.size(); ++i)
    if (SphLayout<D>::a[i] == S) return static_cast<int>(i);
  return -1;
}
template <int D, SphSlot S>
constexpr int slotInB() {
  for (std::size_t i = 0; i < SphLayout<D>::b.size(); ++i)
    if (SphLayout<D>::b[i] == S) return static_cast<int>(i);
  return -1;
}

// The particle state as forEachPair finds it, from which the records are
// written: 1/rho and m p/rho^2 once a particle, not once a pair.
struct SphState {
  const scalar *U, *Uv, *rho, *p, *rhoH;
  const label* type;
  label fluid;
  scalar rho0, mass;
  SphState(const SphContext& c, const scalar* hydrostatic)
      : U(c.U->data()->data()),
        Uv(c.Uv->data()->data()),
        rho(c.rho->data()),
        p(c.p->data()),
        rhoH(hydrostatic),
        type(c.type->data()),
        fluid(c.fluid),
        rho0(c.rho0),
        mass(c.mass) {}
  // 1/rho, m p/rho^2, rho - rhoH (rho - rho0 where no term gives rhoH) and
  // the signed density of particle k.
  struct Derived {
    scalar invRho, mpOverRho2, rhoE, signedRho;
  };
  Derived derived(std::size_t k) const {
    const scalar ir = 1 / rho[k];
    return {ir, mass * p[k] * ir * ir, rho[k] - (rhoH ? rhoH[k] : rho0), type[k] == fluid ? rho[k] : -rho[k]};
  }
};

template <SphSlot S>
[[gnu::always_inline]] inline scalar sphSlotValue(const SphState& st, const SphState::Derived& d, std::size_t k) {
  using enum SphSlot;
  if constexpr (S == ux) return st.U[3 * k];
  if constexpr (S == uy) return st.U[3 * k + 1];
  if constexpr (S == uz) return st.U[3 * k + 2];
  if constexpr (S == vx) return st.Uv[3 * k];
  if constexpr (S == vy) return st.Uv[3 * k + 1];
  if constexpr (S == vz) return st.Uv[3 * k + 2];
  if constexpr (S == signedRho) return d.signedRho;
  if constexpr (S == mpOverRho2) return d.mpOverRho2;
  if constexpr (S == invRho) return d.invRho;
  if constexpr (S == rhoE) return d.rhoE;
  if constexpr (S == zero) return 0;
}

template <class Real, auto& Layout, std::size_t... I>
[[gnu::always_inline]] inline void packSlots(const SphState& st, const SphState::Derived& d, std::size_t k, Real* out,
                                             std::index_sequence<I...>) {
  ((out[I] = static_cast<Real>(sphSlotValue<Layout[I]>(st, d, k))), ...);
}

// Particle k's records: A (eight values) and, in 3D, B (nb values, those
// past the layout zero).
template <int D, class Real, std::size_t NB>
[[gnu::always_inline]] inline void packRecord(const SphState& st, std::size_t k, Real* a, Real* b) {
  const SphState::Derived d = st.derived(k);
  packSlots<Real, SphLayout<D>::a>(st, d, k, a, std::make_index_sequence<8>{});
  if constexpr (D == 3) {
    constexpr std::size_t used = SphLayout<D>::b.size();
    packSlots<Real, SphLayout<D>::b>(st, d, k, b, std::make_index_sequence<used>{});
    for (std::size_t q = used; q < NB; ++q) b[q] = 0;
  }
}

// The side of a particle from its slots: g gives T slot<S>() (record A or
// B, or zero for a slot the layout does not hold), abs(T) and flag(T) (1
// where the value is positive, 0 elsewhere). A macro, so that each build's
// reader expands it in its own target: a function compiled for AVX-512 does
// not inline a plain one that uses its intrinsics, nor the other way round.
#define SPUME_SPH_SIDE_FROM_SLOTS(T, g)                                                                 \
  SphSideT<T> {                                                                                         \
    g.template slot<SphSlot::ux>(), g.template slot<SphSlot::uy>(), g.template slot<SphSlot::uz>(),     \
        g.template slot<SphSlot::vx>(), g.template slot<SphSlot::vy>(), g.template slot<SphSlot::vz>(), \
        g.abs(g.template slot<SphSlot::signedRho>()), g.template slot<SphSlot::invRho>(),               \
        g.template slot<SphSlot::mpOverRho2>(), g.template slot<SphSlot::rhoE>(),                       \
        g.flag(g.template slot<SphSlot::signedRho>())                                                   \
  }

// A particle's records of doubles (SphPairSimd.hpp's AVX-512 rows, and the
// scalar rows): A = 64 bytes, B = 32 (3D).
struct alignas(64) SphRecordA {
  scalar v[8];
};
struct alignas(32) SphRecordB {
  scalar v[4];
};
struct SphRecords {
  std::vector<SphRecordA> a;
  std::vector<SphRecordB> b;
};
// Written by the calling thread before the rows run, read by all.
inline SphRecords& doubleRecordStore() {
  static SphRecords r;
  return r;
}

// Records k of particle k, as the scalar rows read them.
template <int D>
struct SphRecordSlots {
  using T = scalar;
  const SphRecordA& a;
  const SphRecordB* b;
  template <SphSlot S>
  [[gnu::always_inline]] scalar slot() const {
    constexpr int ia = slotInA<D, S>(), ib = slotInB<D, S>();
    if constexpr (ia >= 0)
      return a.v[ia];
    else if constexpr (ib >= 0)
      return b->v[ib];
    else
      return 0;
  }
  static scalar abs(scalar v) { return std::abs(v); }
  static scalar flag(scalar v) { return v > 0 ? scalar(1) : scalar(0); }
};

}  // namespace Spume::detail
