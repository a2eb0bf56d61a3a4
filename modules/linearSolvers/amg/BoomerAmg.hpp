#pragma once
// amg: conjugate gradients preconditioned by one V-cycle of hypre's
// BoomerAMG (Henson & Yang 2002), for the MPS pressure equation, whose
// Jacobi-CG iteration count grows with the resolution (909 at 246 k
// particles): an algebraic multigrid V-cycle damps the error on every scale
// at once, so the iteration count stays nearly flat in N.
//
// Tolerance: hypre's PCG with the two-norm stops at |b - Ax| / |b|, the
// definition every Spume solver uses; the final residual is recomputed here.
// The matrix goes to hypre through its IJ interface, one copy per step:
// hypre's ParCSR wants each row's diagonal first, which Eigen's sorted rows
// do not have, so no view of Eigen's arrays is possible.
//
// setupEvery N rebuilds the AMG hierarchy every N solves (and whenever the
// number of rows changes); in between, the hierarchy of an earlier matrix
// preconditions CG on the new one. That stays a valid symmetric positive
// definite preconditioner; it only grows less effective as the particles move.
//
// hypre (Debian's build) is MPI-based: the first amg solver initialises MPI
// as a single process (MPI_Init_thread) unless the program did, and the plugin
// finalises it at exit. It lives in liblinearSolvers-amg.so, loaded only by a
// case that names it, so no other run loads hypre or MPI.
#include <HYPRE.h>
#include <HYPRE_IJ_mv.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>

#include <vector>

#include "numerics/LinearSolver.hpp"

namespace Spume {

class BoomerAmg final : public LinearSolver {
 public:
  explicit BoomerAmg(const Dictionary& dict);
  ~BoomerAmg() override;
  BoomerAmg(const BoomerAmg&) = delete;
  BoomerAmg& operator=(const BoomerAmg&) = delete;
  static std::vector<KeywordInfo> keywords();

 protected:
  void solveSystem(const Matrix& A, const Vector& b, Vector& x, SolverPerformance& perf) override;
  void solveDistributedSystem(const DistributedMatrix& A, const Vector& b, Vector& x, SolverPerformance& perf) override;

 public:
  bool solvesDistributed() const override { return true; }

 private:
 private:
  void freeHierarchy();
  void configure(HYPRE_Solver amg) const;
  HYPRE_ParCSRMatrix assemble(MPI_Comm comm, HYPRE_BigInt lo, HYPRE_Int n, HYPRE_IJMatrix& ij);
  HYPRE_ParVector vector(MPI_Comm comm, HYPRE_BigInt lo, HYPRE_Int n, const double* v, HYPRE_IJVector& out);
  HYPRE_Int pcg(MPI_Comm comm, HYPRE_IJMatrix& ij, HYPRE_ParCSRMatrix A, HYPRE_ParVector b, HYPRE_ParVector x,
                bool rebuild);

  double strongThreshold_;
  int coarsening_, interpolation_, smoother_, aggressiveLevels_, maxElements_, setupEvery_;
  HYPRE_Solver amg_ = nullptr;            // the hierarchy kept between solves
  HYPRE_IJMatrix setupMatrix_ = nullptr;  // the matrix it was built from (hypre keeps pointers into it)
  HYPRE_Int rows_ = -1;
  HYPRE_BigInt first_ = 0;    // this rank's first row (distributed solves)
  bool distributed_ = false;  // the hierarchy is of a distributed system
  int solvesSinceSetup_ = 0;
  std::vector<HYPRE_Int> ncols_, offdCols_, diagCols_;
  std::vector<HYPRE_BigInt> rowIndex_, colIndex_;
  std::vector<double> values_;
};

}  // namespace Spume
