// Registers a kernel under a name libkernels.so already uses: loading both
// must be a fatal error naming the two libraries.
#include "numerics/Kernel.hpp"

namespace Spume {

class DuplicateKernel : public KernelBase<DuplicateKernel> {
 public:
  DuplicateKernel(const Dictionary&, int dim, scalar l0) : KernelBase<DuplicateKernel>(dim, l0) { radius_ = l0; }
  scalar wImpl(scalar) const { return 0; }
  scalar dwdrImpl(scalar) const { return 0; }
};

SPUME_REGISTER(Kernel, DuplicateKernel, "wendlandC2", "a duplicate, for the tests")

}  // namespace Spume

SPUME_PLUGIN()
