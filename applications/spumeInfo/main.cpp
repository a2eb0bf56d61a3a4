// spumeInfo: what this Spume can do. Loads every plugin on the plugin path and
// lists each model family, its models with library and description; with
// -family F -model M, every keyword of M with default, unit and meaning.
#include <algorithm>
#include <cstring>
#include <iomanip>
#include <iostream>

#include "core/error.hpp"
#include "dictionary/Dictionary.hpp"
#include "geometry/Region.hpp"
#include "registry/PluginLoader.hpp"
#include "registry/Registry.hpp"
#include "solver/Runner.hpp"

using namespace Spume;

static void usage() {
  std::cout << "Usage: spumeInfo [-family F] [-model M] [-libs] [-help]\n"
               "  (no option)     every family and model, with its library and description\n"
               "  -family F       the models of family F\n"
               "  -model M        the keywords model M reads (with -family F if the name is ambiguous)\n"
               "  -libs           the plugin libraries found and the search path\n";
}

static void printModel(const FamilyInfo& f, const ModelInfo& m) {
  std::cout << f.name << " '" << m.name << "' (" << m.library << ")\n  " << m.description << "\n";
  const std::vector<KeywordInfo> keywords = m.keywords();
  if (keywords.empty()) {
    std::cout << "  reads no keyword\n";
    return;
  }
  std::size_t wk = 8, wd = 8, wu = 5, wr = 6;
  for (const auto& k : keywords) {
    wk = std::max(wk, k.name.size());
    wd = std::max(wd, k.defaultValue.empty() ? std::size_t(10) : k.defaultValue.size());
    wu = std::max(wu, k.unit.size());
    wr = std::max(wr, k.range.size());
  }
  const int ck = static_cast<int>(wk + 2), cd = static_cast<int>(wd + 2), cu = static_cast<int>(wu + 2),
            cr = static_cast<int>(wr + 2);
  std::cout << "  " << std::left << std::setw(ck) << "keyword" << std::setw(cd) << "default" << std::setw(cu) << "unit"
            << std::setw(cr) << "range"
            << "meaning\n";
  for (const auto& k : keywords)
    std::cout << "  " << std::setw(ck) << k.name << std::setw(cd)
              << (k.defaultValue.empty() ? "(required)" : k.defaultValue) << std::setw(cu) << k.unit << std::setw(cr)
              << (k.range.empty() ? "-" : k.range) << k.meaning << "\n";
}

int main(int argc, char** argv) {
  std::string family, model;
  bool libs = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "-family") && i + 1 < argc)
      family = argv[++i];
    else if (!std::strcmp(argv[i], "-model") && i + 1 < argc)
      model = argv[++i];
    else if (!std::strcmp(argv[i], "-libs"))
      libs = true;
    else if (!std::strcmp(argv[i], "-help") || !std::strcmp(argv[i], "--help")) {
      usage();
      return 0;
    } else {
      std::cerr << "spumeInfo: unknown argument '" << argv[i] << "'\n";
      usage();
      return 1;
    }
  }
  try {
    auto& loader = PluginLoader::global();
    for (const auto& lib : loader.available()) loader.load(lib.string());
    // The driver's own dictionaries, documented like models.
    ModelInfo controlDict;
    controlDict.name = "controlDict";
    controlDict.description = "system/controlDict: solver, libraries, time and write control, checks, domain";
    controlDict.keywordsOf = &Runner::keywords;
    Registry::global().add("caseDictionary", "", std::move(controlDict));
    ModelInfo particleDict;
    particleDict.name = "particleDict";
    particleDict.description = "system/particleDict: what spumeGen fills with particles";
    particleDict.keywordsOf = &Region::particleDictKeywords;
    Registry::global().add("caseDictionary", "", std::move(particleDict));
    const auto& reg = Registry::global();
    if (libs) {
      std::cout << "Plugin search path:\n";
      for (const auto& d : loader.searchPath()) std::cout << "  " << d.string() << "\n";
      std::cout << "Plugins loaded:\n";
      for (const auto& l : loader.loaded()) std::cout << "  " << l << "\n";
      return 0;
    }
    if (!model.empty()) {
      int shown = 0;
      for (const auto& fname : reg.familyNames()) {
        if (!family.empty() && fname != family) continue;
        const FamilyInfo& f = *reg.findFamily(fname);
        auto it = f.models.find(model);
        if (it == f.models.end()) continue;
        printModel(f, it->second);
        ++shown;
      }
      if (!shown) {
        std::vector<std::string> all;
        for (const auto& fname : reg.familyNames())
          if (family.empty() || fname == family)
            for (const auto& n : reg.findFamily(fname)->modelNames()) all.push_back(n);
        const auto close = closestMatches(model, all);
        std::string msg = "no model '" + model + "'" + (family.empty() ? "" : " in family '" + family + "'");
        for (std::size_t i = 0; i < close.size(); ++i) msg += (i ? " or '" : "; did you mean '") + close[i] + "'";
        throw FatalError(msg + (close.empty() ? "" : "?"));
      }
      return 0;
    }
    if (!family.empty() && !reg.findFamily(family)) {
      std::string known;
      for (const auto& f : reg.familyNames()) known += " " + f;
      auto close = closestMatches(family, reg.familyNames());
      throw FatalError("unknown family '" + family + "'" + (close.empty() ? "" : "; did you mean '" + close[0] + "'?") +
                       "  families:" + known);
    }
    for (const auto& fname : reg.familyNames()) {
      if (!family.empty() && fname != family) continue;
      const FamilyInfo& f = *reg.findFamily(fname);
      std::cout << fname << " (" << f.models.size() << ")\n";
      std::size_t wn = 0, wl = 0;
      for (const auto& [name, m] : f.models) {
        wn = std::max(wn, name.size());
        wl = std::max(wl, m.library.size());
      }
      for (const auto& [name, m] : f.models)
        std::cout << "  " << std::left << std::setw(static_cast<int>(wn + 2)) << name
                  << std::setw(static_cast<int>(wl + 2)) << m.library << m.description << "\n";
      std::cout << "\n";
    }
    return 0;
  } catch (const std::exception& e) {
    return reportFatal(e, "spumeInfo");
  }
}
