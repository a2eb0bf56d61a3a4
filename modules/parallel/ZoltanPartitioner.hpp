#pragma once
// Zoltan's recursive coordinate bisection (Boman et al., Zoltan User's Guide,
// Sandia; Berger & Bokhari 1987): the box of the particles is cut by planes
// normal to the coordinate axes into one brick per rank, each brick holding
// the same weight. The cuts are kept (KEEP_CUTS), so any point or box can be
// located afterwards without communication; a new partition starts from the
// last one's cuts (RCB_REUSE), so that rebalancing moves few particles.
#include <mpi.h>

#include "parallel/Communicator.hpp"

struct Zoltan_Struct;

namespace Spume {

class ZoltanPartitioner final : public Partitioner {
 public:
  ZoltanPartitioner(MPI_Comm comm, int dimension);
  ~ZoltanPartitioner() override;
  void partition(const std::vector<Vec3>& x, const std::vector<double>& weight) override;
  int owner(const Vec3& x) const override;
  void ranksTouching(const Vec3& lo, const Vec3& hi, std::vector<int>& out) const override;
  std::string description() const override { return "Zoltan RCB (recursive coordinate bisection)"; }

  // The partition's input, for Zoltan's query functions.
  const std::vector<Vec3>* x_ = nullptr;
  const std::vector<double>* w_ = nullptr;
  int dimension_;

 private:
  Zoltan_Struct* zz_ = nullptr;
  int ranks_ = 1;
  bool partitioned_ = false;
  mutable std::vector<int> procs_;
};

}  // namespace Spume
