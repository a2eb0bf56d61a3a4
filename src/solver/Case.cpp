#include "solver/Case.hpp"

#include <iostream>

#include "dictionary/Keyword.hpp"
#include "parallel/Communicator.hpp"

namespace fs = std::filesystem;

namespace Spume {

namespace {
const Keyword<label> dimensionsKw{"dimensions", 2, "-", "2 or 3", Range::closed(2, 3)};
}  // namespace

std::vector<KeywordInfo> Case::keywords() { return {dimensionsKw.info()}; }

Case::Case(const fs::path& dir) : dir_(fs::absolute(dir).lexically_normal()) {
  if (dir_.filename().empty()) dir_ = dir_.parent_path();
  if (!fs::is_directory(dir_)) throw FatalError("case directory '" + dir.string() + "' does not exist");
  const Dictionary& cd = dict("system/controlDict");
  dimension_ = dimensionsKw.read(cd);
  domain_ = Domain::read(cd, dimension_);
  time_ = std::make_unique<Time>(cd);
  particles_ = ParticleSet(dimension_);
}

std::string Case::name() const { return dir_.filename().string(); }

bool Case::hasDict(const std::string& relPath) const {
  return dicts_.count(relPath) || fs::is_regular_file(dir_ / relPath);
}

const Dictionary& Case::dict(const std::string& relPath) const {
  auto it = dicts_.find(relPath);
  if (it != dicts_.end()) return *it->second;
  const fs::path file = dir_ / relPath;
  if (!fs::is_regular_file(file))
    throw FatalError("cannot open " + relPath + " in case " + dir_.string() + " (" + file.string() + ")");
  auto d = std::make_unique<Dictionary>(Dictionary::fromFile(file));
  return *dicts_.emplace(relPath, std::move(d)).first->second;
}

const Dictionary& Case::optionalDict(const std::string& relPath) const {
  if (hasDict(relPath)) return dict(relPath);
  auto d = std::make_unique<Dictionary>();
  return *dicts_.emplace(relPath, std::move(d)).first->second;
}

std::ostream& Case::log() const {
  static std::ostream quiet(nullptr);  // discards
  return Communicator::world().master() ? std::cout : quiet;
}

void Case::reportUnused() const {
  for (const auto& [path, d] : dicts_) d->reportUnused();
}

}  // namespace Spume
