#pragma once
// A model family that exists only in the tests: its models live in
// libtestFamilyModels.so, loaded on first selection of an unknown name.
#include "registry/RunTimeSelectionTable.hpp"

namespace Spume {

class TestModel {
 public:
  static constexpr const char* familyName = "testModel";
  static constexpr const char* pluginName = "testFamilyModels";
  using Table = RunTimeSelectionTable<TestModel, const Dictionary&>;
  virtual ~TestModel() = default;
  virtual scalar value() const = 0;
};

}  // namespace Spume
