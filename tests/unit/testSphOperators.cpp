// The discrete SPH operators of wcsph on a perfect lattice: the kernel
// gradient consistency conditions, and the pressure acceleration of a linear
// pressure field and the XSPH velocity of a quadratic velocity field computed
// by the solver itself (one tiny step through the driver), at interior
// particles (more than a kernel support from the edge).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "geometry/Lattice.hpp"
#include "io/TimeDirectory.hpp"
#include "numerics/Kernel.hpp"
#include "particles/NeighbourSearch.hpp"
#include "solver/Runner.hpp"

using namespace Spume;
namespace fs = std::filesystem;

namespace {

// Interior of the box [0, L]^d: farther than `margin` from every face.
bool interior(const Vec3& x, scalar L, scalar margin, int dim) {
  for (int d = 0; d < dim; ++d)
    if (x[d] < margin || x[d] > L - margin) return false;
  return true;
}

void write(const fs::path& f, const std::string& text) {
  fs::create_directories(f.parent_path());
  std::ofstream(f) << text;
}

// The fluid lattice [0, L]^2 at l0 = 0.01 (L = 0.3) without walls, its
// pressure and velocity set by init(x, p, U), through one step of dt with
// the given system/schemes and constant/physicalProperties; the particles
// before (`before`) and after the step (returned).
constexpr scalar latticeL0 = 0.01, latticeL = 0.3;
ParticleSet latticeStep(const std::string& name, scalar dt, const std::string& schemes, const std::string& properties,
                        const std::function<void(const Vec3&, scalar&, Vec3&)>& init, ParticleSet& before) {
  const fs::path c = fs::temp_directory_path() / ("spumeSph" + name + "_" + std::to_string(getpid()));
  fs::remove_all(c);
  std::ostringstream cd;
  cd << std::setprecision(17) << "solver wcsph; dimensions 2; startFrom startTime; startTime 0; endTime " << dt
     << "; deltaT " << dt << ";\nadjustTimeStep no; writeControl timeStep; writeInterval 1;\n";
  write(c / "system/controlDict", cd.str());
  write(c / "system/schemes", schemes);
  write(c / "constant/physicalProperties", properties);
  ParticleSet& p = before;
  p = ParticleSet(2);
  const auto x = boxLattice(Vec3::Zero(), Vec3(latticeL, latticeL, 0), latticeL0, 2);
  p.resize(x.size());
  p.typeIndex("fluid");
  auto& pr = p.addField<scalar>("p", 0);
  auto& U = p.addField<Vec3>("U", Vec3::Zero());
  for (std::size_t i = 0; i < x.size(); ++i) {
    p.positions()[i] = x[i];
    p.ids()[i] = static_cast<globalId>(i);
    p.types()[i] = 0;
    init(x[i], pr[i], U[i]);
  }
  Dictionary state;
  state.add("particleSpacing", "0.01");
  writeTimeDirectory(c, "0", 0, p, state);
  {
    Runner runner(c);
    runner.run();
  }
  const auto dirs = listTimeDirectories(c);
  if (dirs.size() < 2) throw std::runtime_error("latticeStep: no time directory written in " + c.string());
  ParticleSet q = readTimeDirectory(c / dirs.back().name);
  fs::remove_all(c);
  if (q.ids() != p.ids()) throw std::runtime_error("latticeStep: particles renumbered");
  return q;
}

}  // namespace

// sum_j V_j grad_i W_ij = 0 and sum_j V_j x_ij (x) grad_i W_ij = -I, with
// x_ij = x_i - x_j (with r_ij = x_j - x_i it is +I): the conditions for the
// SPH gradient of constant and linear fields.
TEST(SphOperators, KernelGradientConsistencyOnALattice) {
  const scalar l0 = 0.01;
  // Lattice quadrature error of the second condition at the default h:
  // cubicSpline (h 1.2 l0) is the coarsest, 3% in 3D.
  const std::vector<std::pair<std::string, scalar>> kernels{
      {"wendlandC2", 0.01}, {"quinticSpline", 0.01}, {"cubicSpline", 0.035}};
  for (const auto& [type, tolerance] : kernels) {
    for (int dim : {2, 3}) {
      const Dictionary d = Dictionary::fromString("type " + type + ";");
      auto kernel = Kernel::New(d, dim, l0);
      const int n = dim == 2 ? 20 : 12;
      const scalar L = n * l0;
      const auto x = boxLattice(Vec3::Zero(), Vec3::Constant(L), l0, dim);
      NeighbourSearch search(dim, kernel->radius());
      NeighbourList list;
      search.build(x, list);
      std::vector<Vec3> gradW;
      kernel->gradients(list, gradW);
      const scalar V = std::pow(l0, dim);
      Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
      if (dim == 2) I(2, 2) = 0;
      int checked = 0;
      for (std::size_t i = 0; i < x.size(); ++i) {
        if (!interior(x[i], L, kernel->radius(), dim)) continue;
        Vec3 s0 = Vec3::Zero();
        Eigen::Matrix3d s1 = Eigen::Matrix3d::Zero();
        for (std::size_t k = list.begin(i); k < list.end(i); ++k) {
          s0 += V * gradW[k];
          s1 += V * (-list.rij[k]) * gradW[k].transpose();
        }
        EXPECT_LT(s0.norm() * l0, 1e-12) << type << ' ' << dim << "D particle " << i;
        EXPECT_LT((s1 + I).norm(), tolerance) << type << ' ' << dim << "D particle " << i << "\n" << s1;
        ++checked;
      }
      EXPECT_GT(checked, 0) << type << ' ' << dim << "D";
    }
  }
}

// p = p0 + G.x on a fluid lattice without walls or gravity: after one step of
// 1e-9 s the velocity is dt times the pressure acceleration, -G/rho in the
// interior, to the lattice quadrature error of the kernel (0.4% for
// wendlandC2 at h = 1.5 l0).
TEST(SphOperators, PressureGradientOfALinearField) {
  const Vec3 G(2000, -1000, 0);
  const scalar p0 = 5000, l0 = latticeL0, L = latticeL;
  ParticleSet p;
  const ParticleSet q = latticeStep(
      "Gradient", 1e-9,
      "kernel { type wendlandC2; h 1.5; }\ndensityDiffusion { type none; }\nviscosity { type artificial; }\n",
      "rho 1000; g (0 0 0); soundSpeed 100;\n", [&](const Vec3& x, scalar& pr, Vec3&) { pr = p0 + G.dot(x); }, p);
  const auto& U = q.field<Vec3>("U");
  const auto& rho = q.field<scalar>("rho");
  int checked = 0;
  scalar worst = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (!interior(q.positions()[i], L, 3.1 * l0, 2)) continue;
    const Vec3 a = U[i] / 1e-9;
    const Vec3 expected = -G / rho[i];
    worst = std::max(worst, (a - expected).norm() / expected.norm());
    ++checked;
  }
  EXPECT_GT(checked, 400);
  EXPECT_LT(worst, 0.006) << "relative error of the pressure acceleration";
}

// XSPH (xsph { epsilon 0.5; }) on the lattice, through one step of the
// driver: with u = (A y^2, 0) and a uniform density the particles move with
//   u_i + epsilon sum_j V (u_j - u_i) W_ij = u_i + epsilon A sum_j V dy^2 W_ij
// at interior particles (the first moment sum_j V dy W_ij vanishes by
// symmetry), the lattice's second moment computed here from the kernel.
// Pressure zero, no viscosity, no gravity: nothing else moves them.
// The default epsilon and another one (the value given must be the one used).
TEST(SphOperators, XsphCorrectionOfAQuadraticVelocity) {
  for (const scalar epsilon : {0.5, 0.25}) {
    SCOPED_TRACE(epsilon);
    const scalar dt = 1e-6, A = 1, l0 = latticeL0, L = latticeL;
    ParticleSet p;
    const ParticleSet q = latticeStep(
        "Xsph", dt,
        "kernel { type wendlandC2; h 1.5; }\ndensityDiffusion { type none; }\n"
        "viscosity { type artificial; alpha 0; }\nxsph { epsilon " +
            std::to_string(epsilon) + "; }\n",
        "rho 1000; g (0 0 0); soundSpeed 100;\n",
        [&](const Vec3& x, scalar&, Vec3& U) { U = Vec3(A * x.y() * x.y(), 0, 0); }, p);
    const auto& x = p.positions();
    Dictionary kd;
    kd.add("type", "wendlandC2");
    kd.add("h", "1.5");
    const auto kernel = Kernel::New(kd, 2, l0);
    scalar M2 = 0;  // sum_j V dy^2 W over the lattice
    for (int a = -5; a <= 5; ++a)
      for (int b = -5; b <= 5; ++b) M2 += l0 * l0 * std::pow(b * l0, 2) * kernel->w(std::hypot(a * l0, b * l0));
    ASSERT_GT(M2, 0);
    int checked = 0;
    scalar worst = 0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      if (!interior(x[i], L, 3.1 * l0, 2)) continue;
      const Vec3 moved = (q.positions()[i] - x[i]) / dt;
      const Vec3 expected(A * x[i].y() * x[i].y() + epsilon * A * M2, 0, 0);
      worst = std::max(worst, (moved - expected).norm() / (epsilon * A * M2));
      ++checked;
    }
    EXPECT_GT(checked, 400);
    EXPECT_LT(worst, 1e-4) << "error of the XSPH velocity relative to the correction";
  }
}

// The laminar viscous term (Morris et al. 1997) on the lattice, through one
// step of the driver: for u = (A y^2, 0) at a uniform density the
// acceleration is nu lap u = (2 A nu, 0) at interior particles, to the
// lattice quadrature error of the operator (and the 0.01 h^2 that keeps it
// finite).
TEST(SphOperators, LaminarViscosityOfAQuadraticVelocity) {
  const scalar dt = 1e-6, A = 1, nu = 1e-3, l0 = latticeL0, L = latticeL;
  ParticleSet p;
  const ParticleSet q = latticeStep(
      "Laminar", dt,
      "kernel { type wendlandC2; h 1.5; }\ndensityDiffusion { type none; }\nviscosity { type laminar; }\n",
      "rho 1000; nu 1e-3; g (0 0 0); soundSpeed 100;\n",
      [&](const Vec3& x, scalar&, Vec3& U) { U = Vec3(A * x.y() * x.y(), 0, 0); }, p);
  const auto& x = p.positions();
  const auto& U = p.field<Vec3>("U");
  const auto& Unew = q.field<Vec3>("U");
  int checked = 0;
  scalar worst = 0;
  const Vec3 expected(2 * A * nu, 0, 0);
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (!interior(x[i], L, 3.1 * l0, 2)) continue;
    const Vec3 a = (Unew[i] - U[i]) / dt;
    worst = std::max(worst, (a - expected).norm() / expected.norm());
    ++checked;
  }
  EXPECT_GT(checked, 400);
  std::cout << "laminar viscosity on the lattice: largest relative error " << worst << "\n";
  EXPECT_LT(worst, 0.03) << "relative error of nu lap u";
}
