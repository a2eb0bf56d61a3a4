#include "solver/FunctionObject.hpp"

namespace Spume {

FunctionObject::FunctionObject(const std::string& name, const Dictionary&, Case& c)
    : name_(name), case_(c), startTimeName_(Time::timeName(c.time().value())) {}

std::filesystem::path FunctionObject::outputDir() const {
  auto dir = case_.path() / "postProcessing" / name_ / startTimeName_;
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace Spume
