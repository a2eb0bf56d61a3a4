// Two models of the test family, one reading a keyword.
#include "TestFamily.hpp"

namespace Spume {

class ConstantModel : public TestModel {
 public:
  explicit ConstantModel(const Dictionary& d) : value_(d.getOrDefault<scalar>("value", 1.5)) {}
  static std::vector<KeywordInfo> keywords() { return {{"value", "1.5", "-", "the value returned"}}; }
  scalar value() const override { return value_; }

 private:
  scalar value_;
};

class ZeroModel : public TestModel {
 public:
  explicit ZeroModel(const Dictionary&) {}
  scalar value() const override { return 0; }
};

SPUME_REGISTER(TestModel, ConstantModel, "constant", "returns the keyword value")
SPUME_REGISTER(TestModel, ZeroModel, "zero", "returns zero")

}  // namespace Spume

SPUME_PLUGIN()
