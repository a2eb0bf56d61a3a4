#pragma once
// Loads plugin libraries (CMake MODULE libraries) with dlopen. Search path:
// $SPUME_PLUGIN_PATH (colon-separated), then the build tree's lib/spume, then
// the install prefix's lib/spume. Each plugin exports its ABI version
// (SPUME_PLUGIN below), checked after loading. A library that fails to load
// is a fatal error with the loader's message; one that registers nothing, a
// warning.
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace Spume {

struct FamilyInfo;

// Bumped whenever a core interface a plugin uses changes incompatibly.
// 2: Kernel::pairValues; 3: Kernel::values; 4: NeighbourSearch::setGeometry,
// Kernel::pairValues gone.
inline constexpr int pluginAbiVersion = 4;

class PluginLoader {
 public:
  static PluginLoader& global();

  std::vector<std::filesystem::path> searchPath() const;
  // Absolute path of a library given by name ("libkernels.so") or path.
  std::optional<std::filesystem::path> find(const std::string& lib) const;
  // Load once; `file`/`line` locate the request (a libs entry) in errors.
  void load(const std::string& lib, const std::string& file = "", int line = 0);
  bool isLoaded(const std::string& lib) const;
  const std::vector<std::string>& loaded() const { return loadedNames_; }
  // Load every library on the path that the family's pattern names (e.g.
  // lib*Solver.so), ignoring those that fail: used to list what exists.
  void loadAllMatching(const FamilyInfo& family);
  // Every plugin library found on the search path (for spumeInfo).
  std::vector<std::filesystem::path> available() const;

 private:
  PluginLoader() = default;
  std::set<std::string> loadedSet_;
  std::vector<std::string> loadedNames_;
};

}  // namespace Spume

// Put once in one .cpp file of every plugin.
#define SPUME_PLUGIN() \
  extern "C" __attribute__((visibility("default"))) int spumePluginAbiVersion() { return ::Spume::pluginAbiVersion; }
