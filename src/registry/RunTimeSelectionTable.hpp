#pragma once
// Typed run-time selection: name -> factory for one model family.
//
//   class Kernel {
//    public:
//     static constexpr const char* familyName = "kernel";
//     static constexpr const char* pluginName = "kernels";   // libkernels.so
//     using Table = RunTimeSelectionTable<Kernel, const Dictionary&, int>;
//   };
//   SPUME_REGISTER(Kernel, MpsKernel, "mps", "w = re/r - 1 (Koshizuka & Oka 1996)");
//
// A model class may declare `static std::vector<KeywordInfo> keywords();`,
// which spumeInfo prints. Selecting a name that is not registered loads the
// family's plugin first; if the name is still unknown, the error names the
// file and line of the entry, the closest names and every registered one.
#include <functional>
#include <memory>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "dictionary/Dictionary.hpp"
#include "registry/PluginLoader.hpp"
#include "registry/Registry.hpp"

namespace Spume {

template <class Base, class... Args>
class RunTimeSelectionTable {
 public:
  using Factory = std::function<std::unique_ptr<Base>(Args...)>;

  static FamilyInfo& family() { return Registry::global().family(Base::familyName, Base::pluginName); }

  template <class Model>
  static bool add(const std::string& name, const std::string& description) {
    ModelInfo info;
    info.name = name;
    info.description = description;
    if constexpr (requires { Model::keywords(); }) info.keywordsOf = &Model::keywords;
    info.factory = std::make_shared<Factory>(
        [](Args... args) -> std::unique_ptr<Base> { return std::make_unique<Model>(std::forward<Args>(args)...); });
    Registry::global().add(Base::familyName, Base::pluginName, std::move(info));
    return true;
  }

  static bool found(const std::string& name) { return family().models.count(name) != 0; }

  // Make sure `name` is registered, loading the family's plugin if needed,
  // then lib<plugin>-<name>.so: a model with a heavy dependency of its own
  // (amg and hypre/MPI in liblinearSolvers-amg.so) lives in a library of its
  // own, loaded only by a case that names it.
  static const ModelInfo& lookup(const std::string& name, const std::string& file = "", int line = 0) {
    auto& f = family();
    auto& loader = PluginLoader::global();
    if (!f.models.count(name)) {
      const std::string lib = f.pluginFor(name);
      if (!loader.isLoaded(lib) && loader.find(lib)) loader.load(lib, file, line);
    }
    if (!f.models.count(name) && f.pluginPattern.find("{name}") == std::string::npos) {
      const std::string own = "lib" + f.pluginPattern + "-" + name + ".so";
      if (!loader.isLoaded(own) && loader.find(own)) loader.load(own, file, line);
    }
    auto it = f.models.find(name);
    if (it == f.models.end() && f.pluginPattern.find("{name}") != std::string::npos) {
      // One library per model (solvers): load them all to say what was meant.
      loader.loadAllMatching(f);
      it = f.models.find(name);
    }
    if (it == f.models.end()) {
      std::ostringstream msg;
      msg << "unknown " << f.name << " '" << name << "'";
      auto close = closestMatches(name, f.modelNames());
      msg << "\n    ";
      if (!close.empty()) {
        msg << "did you mean";
        for (std::size_t i = 0; i < close.size(); ++i) msg << (i ? " or '" : " '") << close[i] << "'";
        msg << "?  ";
      }
      msg << "registered:";
      for (const auto& n : f.modelNames()) msg << ' ' << n;
      if (f.models.empty()) msg << " (none: is " << f.pluginFor(name) << " on the plugin path?)";
      throw FatalIOError(msg.str(), file, line);
    }
    return it->second;
  }

  static std::unique_ptr<Base> New(const std::string& name, const std::string& file, int line, Args... args) {
    const auto& info = lookup(name, file, line);
    traceSelection(Base::familyName, name, file, line);
    return (*std::static_pointer_cast<Factory>(info.factory))(std::forward<Args>(args)...);
  }

  // Select by the word value of `keyword` in `dict`, errors located at that entry.
  static std::unique_ptr<Base> New(const Dictionary& dict, const std::string& keyword, Args... args) {
    const Entry& e = dict.lookupEntry(keyword);
    const auto name = Dictionary::convert<word>(e);
    return New(name, e.file(), e.line(), std::forward<Args>(args)...);
  }
};

}  // namespace Spume

#define SPUME_REGISTER_CAT2(a, b) a##b
#define SPUME_REGISTER_CAT(a, b) SPUME_REGISTER_CAT2(a, b)
// Register Model under `name` in Base's family (use once per model, in its .cpp).
#define SPUME_REGISTER(Base, Model, name, description)                                                               \
  namespace {                                                                                                        \
  [[maybe_unused]] const bool SPUME_REGISTER_CAT(spumeRegistered_,                                                   \
                                                 __LINE__) = ::Spume::Base::Table::template add<Model>(name,         \
                                                                                                       description); \
  }
