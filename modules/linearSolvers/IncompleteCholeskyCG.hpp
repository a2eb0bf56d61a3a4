#pragma once
// iccg: conjugate gradient preconditioned by Eigen's incomplete Cholesky
// factorisation (Lin & Moré 1999: the factor keeps, per column, as many
// entries as the matrix has, the largest ones), for symmetric positive
// definite matrices. The matrix is scaled to a unit diagonal first; if a
// pivot is not positive the factorisation restarts with a diagonal shift,
// starting from initialShift and doubling. The factor is rebuilt on every
// solve (particles move, so the matrix does). Warm starts from the x it is
// given.
//
// ordering natural (the default) factors in the particles' own order, which
// for particles kept in cell order is a local one: on lattice-like MPS
// matrices it took about half the iterations of a fill-reducing AMD order
// and saves computing it. amd is for particles numbered at random.
//
// The product with A is threaded as in cg; the two triangular solves of the
// preconditioner are sequential, so iccg gains less from threads than cg.
#include "numerics/LinearSolver.hpp"

namespace Spume {

class IncompleteCholeskyCG final : public LinearSolver {
 public:
  explicit IncompleteCholeskyCG(const Dictionary& dict);
  static std::vector<KeywordInfo> keywords();

 protected:
  void solveSystem(const Matrix& A, const Vector& b, Vector& x, SolverPerformance& perf) override;

 private:
  template <class Ordering>
  void solveOrdered(const Matrix& A, const Vector& b, Vector& x, SolverPerformance& perf) const;

  scalar initialShift_;
  bool amd_;
};

}  // namespace Spume
