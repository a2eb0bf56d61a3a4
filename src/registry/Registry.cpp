#include "registry/Registry.hpp"

#include <algorithm>
#include <cstdlib>

#include "dictionary/Keyword.hpp"

namespace Spume {

void traceSelection(const std::string& family, const std::string& model, const std::string& file, int line) {
  if (std::getenv("SPUME_KEYWORD_TRACE"))
    detail::appendTrace("select\t" + family + '\t' + model + '\t' + file + '\t' + std::to_string(line));
}

std::string FamilyInfo::pluginFor(const std::string& model) const {
  std::string lib = pluginPattern;
  auto pos = lib.find("{name}");
  if (pos != std::string::npos) lib.replace(pos, 6, model);
  return "lib" + lib + ".so";
}

std::vector<std::string> FamilyInfo::modelNames() const {
  std::vector<std::string> names;
  for (const auto& [name, info] : models) names.push_back(name);
  return names;
}

Registry& Registry::global() {
  static Registry registry;
  return registry;
}

FamilyInfo& Registry::family(const std::string& name, const std::string& pluginPattern) {
  auto& f = families_[name];
  if (f.name.empty()) {
    f.name = name;
    f.pluginPattern = pluginPattern;
  }
  return f;
}

const FamilyInfo* Registry::findFamily(const std::string& name) const {
  auto it = families_.find(name);
  return it == families_.end() ? nullptr : &it->second;
}

std::vector<std::string> Registry::familyNames() const {
  std::vector<std::string> names;
  for (const auto& [name, f] : families_) names.push_back(name);
  return names;
}

void Registry::add(const std::string& familyName, const std::string& pluginPattern, ModelInfo info) {
  auto& f = family(familyName, pluginPattern);
  info.library = currentLibrary_.empty() ? "the executable or libspumeCore.so" : currentLibrary_;
  auto it = f.models.find(info.name);
  if (it != f.models.end()) {
    errors_.push_back("duplicate " + familyName + " '" + info.name + "': registered by " + it->second.library +
                      " and again by " + info.library);
    return;
  }
  f.models.emplace(info.name, std::move(info));
}

std::vector<std::string> Registry::takeErrors() {
  std::vector<std::string> e;
  e.swap(errors_);
  return e;
}

std::size_t Registry::countFrom(const std::string& lib) const {
  std::size_t n = 0;
  for (const auto& [fname, f] : families_)
    for (const auto& [mname, m] : f.models) n += (m.library == lib);
  return n;
}

void Registry::removeLibrary(const std::string& lib) {
  for (auto& [fname, f] : families_) std::erase_if(f.models, [&](const auto& kv) { return kv.second.library == lib; });
}

}  // namespace Spume
