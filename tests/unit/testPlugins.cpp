// Run-time selection and plugin loading: every path the loader takes,
// including the failures, with the test plugins of tests/plugins.
#include <gtest/gtest.h>

#include <cstdlib>

#include "../plugins/TestFamily.hpp"
#include "numerics/Kernel.hpp"
#include "solver/ParticleSolver.hpp"

using namespace Spume;

namespace {

class Plugins : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    setenv("SPUME_PLUGIN_PATH", SPUME_BINARY_DIR "/lib/spume-test:" SPUME_BINARY_DIR "/lib/spume", 1);
  }
};

std::string loadError(const std::string& lib) {
  try {
    PluginLoader::global().load(lib, "system/controlDict", 7);
  } catch (const FatalIOError& e) {
    EXPECT_EQ(e.file(), "system/controlDict");
    EXPECT_EQ(e.line(), 7);
    return e.what();
  }
  return "";
}

}  // namespace

TEST_F(Plugins, UnknownModelNameLoadsTheFamilyPlugin) {
  EXPECT_FALSE(PluginLoader::global().isLoaded("libtestFamilyModels.so"));
  Dictionary d = Dictionary::fromString("model constant; value 2.5;");
  auto m = TestModel::Table::New(d, "model", d);
  EXPECT_TRUE(PluginLoader::global().isLoaded("libtestFamilyModels.so"));
  EXPECT_DOUBLE_EQ(m->value(), 2.5);
  const ModelInfo& info = TestModel::Table::lookup("constant");
  EXPECT_EQ(info.library, "libtestFamilyModels.so");
  EXPECT_EQ(info.description, "returns the keyword value");
  ASSERT_EQ(info.keywords().size(), 1u);
  EXPECT_EQ(info.keywords()[0].name, "value");
  EXPECT_EQ(info.keywords()[0].defaultValue, "1.5");
}

TEST_F(Plugins, UnknownNameSaysWhatWasMeantAndWhere) {
  Dictionary d = Dictionary::fromString("\nmodel  constnat;\n", "constant/testModel");
  try {
    TestModel::Table::New(d, "model", d);
    FAIL();
  } catch (const FatalIOError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("unknown testModel 'constnat'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("did you mean 'constant'?"), std::string::npos) << msg;
    EXPECT_NE(msg.find("registered: constant zero"), std::string::npos) << msg;
    EXPECT_EQ(e.file(), "constant/testModel");
    EXPECT_EQ(e.line(), 2);
  }
}

TEST_F(Plugins, SolverNameLoadsItsSolverLibrary) {
  const ModelInfo& info = ParticleSolver::Table::lookup("fallingParticles");
  EXPECT_EQ(info.library, "libfallingParticlesSolver.so");
  try {
    ParticleSolver::Table::lookup("noSuchMethod", "system/controlDict", 3);
    FAIL();
  } catch (const FatalIOError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown solver 'noSuchMethod'"), std::string::npos);
  }
}

TEST_F(Plugins, DuplicateNameIsFatalAndNamesBothLibraries) {
  Dictionary d = Dictionary::fromString("type wendlandC2;");
  Kernel::New(d, 2, 0.1);  // loads libkernels.so
  const std::string msg = loadError("libtestDuplicateKernel.so");
  EXPECT_NE(msg.find("duplicate kernel 'wendlandC2'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("libkernels.so"), std::string::npos) << msg;
  EXPECT_NE(msg.find("libtestDuplicateKernel.so"), std::string::npos) << msg;
  // The original stays in place.
  EXPECT_EQ(Kernel::Table::lookup("wendlandC2").library, "libkernels.so");
}

TEST_F(Plugins, LibraryWithoutAbiVersionIsRejected) {
  const std::string msg = loadError("libtestNoAbi.so");
  EXPECT_NE(msg.find("is not a Spume plugin"), std::string::npos) << msg;
  EXPECT_FALSE(TestModel::Table::found("noAbi"));
}

TEST_F(Plugins, WrongAbiVersionIsRejected) {
  const std::string msg = loadError("libtestWrongAbi.so");
  EXPECT_NE(msg.find("plugin ABI " + std::to_string(pluginAbiVersion + 1)), std::string::npos) << msg;
  EXPECT_FALSE(TestModel::Table::found("wrongAbi"));
}

TEST_F(Plugins, LoadFailurePrintsTheLoaderMessage) {
  const std::string msg = loadError("libtestUnresolved.so");
  EXPECT_NE(msg.find("cannot load plugin library"), std::string::npos) << msg;
  EXPECT_NE(msg.find("undefined symbol"), std::string::npos) << msg;
}

TEST_F(Plugins, MissingLibraryListsTheSearchPath) {
  const std::string msg = loadError("libnoSuchPlugin.so");
  EXPECT_NE(msg.find("cannot find plugin library 'libnoSuchPlugin.so'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("spume-test"), std::string::npos) << msg;
}

TEST_F(Plugins, LibraryThatRegistersNothingIsAWarning) {
  ::testing::internal::CaptureStderr();
  PluginLoader::global().load("libtestEmpty.so");
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("registered no model"), std::string::npos) << err;
  EXPECT_TRUE(PluginLoader::global().isLoaded("libtestEmpty.so"));
}

TEST_F(Plugins, TheShippedTemplateBuildsAndRegisters) {
  PluginLoader::global().load("libmyKernels.so");
  Dictionary d = Dictionary::fromString("type myKernel;");
  auto k = Kernel::New(d, 2, 0.1);
  EXPECT_NEAR(k->radius(), 0.26, 1e-12);
  EXPECT_EQ(Kernel::Table::lookup("myKernel").library, "libmyKernels.so");
}
