// A shared library that registers a model but exports no ABI version.
#include "TestFamily.hpp"

namespace Spume {
class NoAbiModel : public TestModel {
 public:
  explicit NoAbiModel(const Dictionary&) {}
  scalar value() const override { return 2; }
};
SPUME_REGISTER(TestModel, NoAbiModel, "noAbi", "from a library without an ABI version")
}  // namespace Spume
