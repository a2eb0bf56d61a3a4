// A plugin built for another plugin ABI.
#include "TestFamily.hpp"

namespace Spume {
class WrongAbiModel : public TestModel {
 public:
  explicit WrongAbiModel(const Dictionary&) {}
  scalar value() const override { return 3; }
};
SPUME_REGISTER(TestModel, WrongAbiModel, "wrongAbi", "from a library with the wrong ABI version")
}  // namespace Spume

extern "C" __attribute__((visibility("default"))) int spumePluginAbiVersion() { return Spume::pluginAbiVersion + 1; }
