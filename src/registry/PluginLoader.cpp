#include "registry/PluginLoader.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "core/buildConfig.hpp"
#include "core/error.hpp"
#include "registry/Registry.hpp"

namespace fs = std::filesystem;

namespace Spume {

PluginLoader& PluginLoader::global() {
  static PluginLoader loader;
  return loader;
}

std::vector<fs::path> PluginLoader::searchPath() const {
  std::vector<fs::path> path;
  if (const char* env = std::getenv("SPUME_PLUGIN_PATH")) {
    std::stringstream ss(env);
    std::string dir;
    while (std::getline(ss, dir, ':'))
      if (!dir.empty()) path.emplace_back(dir);
  }
  path.emplace_back(SPUME_PLUGIN_BUILD_DIR);
  path.emplace_back(SPUME_PLUGIN_INSTALL_DIR);
  return path;
}

std::optional<fs::path> PluginLoader::find(const std::string& lib) const {
  fs::path p(lib);
  if (p.has_parent_path()) {
    if (fs::exists(p)) return fs::absolute(p);
    return std::nullopt;
  }
  for (const auto& dir : searchPath()) {
    std::error_code ec;
    if (fs::exists(dir / p, ec)) return fs::absolute(dir / p);
  }
  return std::nullopt;
}

bool PluginLoader::isLoaded(const std::string& lib) const {
  return loadedSet_.count(fs::path(lib).filename().string()) != 0;
}

void PluginLoader::load(const std::string& lib, const std::string& file, int line) {
  const std::string name = fs::path(lib).filename().string();
  if (isLoaded(name)) return;
  auto path = find(lib);
  if (!path) {
    std::ostringstream msg;
    msg << "cannot find plugin library '" << lib << "'\n    searched:";
    for (const auto& dir : searchPath()) msg << ' ' << dir.string();
    throw FatalIOError(msg.str(), file, line);
  }
  auto& registry = Registry::global();
  registry.setCurrentLibrary(name);
  void* handle = dlopen(path->c_str(), RTLD_NOW | RTLD_LOCAL);
  registry.setCurrentLibrary("");
  if (!handle) {
    const char* err = dlerror();
    registry.removeLibrary(name);
    throw FatalIOError("cannot load plugin library '" + path->string() + "': " + (err ? err : "unknown error"), file,
                       line);
  }
  auto errors = registry.takeErrors();
  if (!errors.empty()) {
    registry.removeLibrary(name);
    std::string msg = "plugin library '" + path->string() + "':";
    for (const auto& e : errors) msg += "\n    " + e;
    throw FatalIOError(msg, file, line);
  }
  using AbiFn = int (*)();
  auto abi = reinterpret_cast<AbiFn>(dlsym(handle, "spumePluginAbiVersion"));
  if (!abi) {
    registry.removeLibrary(name);
    throw FatalIOError("'" + path->string() + "' is not a Spume plugin (it exports no spumePluginAbiVersion)", file,
                       line);
  }
  if (abi() != pluginAbiVersion) {
    registry.removeLibrary(name);
    throw FatalIOError("plugin '" + path->string() + "' was built for plugin ABI " + std::to_string(abi()) +
                           ", this Spume has ABI " + std::to_string(pluginAbiVersion) + ": rebuild it",
                       file, line);
  }
  loadedSet_.insert(name);
  loadedNames_.push_back(name);
  if (registry.countFrom(name) == 0) warning("plugin library '" + path->string() + "' registered no model", file, line);
}

void PluginLoader::loadAllMatching(const FamilyInfo& family) {
  const std::string pattern = family.pluginFor("\n");
  const auto star = pattern.find('\n');
  const std::string prefix = pattern.substr(0, star), suffix = pattern.substr(star + 1);
  for (const auto& lib : available()) {
    const std::string f = lib.filename().string();
    if (f.size() <= prefix.size() + suffix.size() || f.rfind(prefix, 0) != 0 ||
        f.compare(f.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    try {
      load(lib.string());
    } catch (const FatalError&) {
    }
  }
}

std::vector<fs::path> PluginLoader::available() const {
  std::vector<fs::path> libs;
  std::set<std::string> seen;
  for (const auto& dir : searchPath()) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const auto fname = e.path().filename().string();
      if (e.path().extension() == ".so" && fname.rfind("lib", 0) == 0 && seen.insert(fname).second)
        libs.push_back(e.path());
    }
  }
  std::sort(libs.begin(), libs.end(), [](const auto& a, const auto& b) { return a.filename() < b.filename(); });
  return libs;
}

}  // namespace Spume
