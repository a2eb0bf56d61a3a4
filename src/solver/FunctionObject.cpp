#include "solver/FunctionObject.hpp"

#include "parallel/Communicator.hpp"

namespace Spume {

FunctionObject::FunctionObject(const std::string& name, const Dictionary&, Case& c)
    : name_(name), case_(c), startTimeName_(Time::timeName(c.time().value())) {}

std::filesystem::path FunctionObject::outputDir() const {
  auto dir = case_.path() / "postProcessing" / name_ / startTimeName_;
  if (Communicator::world().master()) std::filesystem::create_directories(dir);
  return dir;
}

void FunctionObject::openOutput(std::ofstream& out, const std::string& file) const {
  if (Communicator::world().master()) out.open(outputDir() / file);
}

std::unique_ptr<std::ofstream> FunctionObject::openOutput(const std::string& file) const {
  auto out = std::make_unique<std::ofstream>();
  openOutput(*out, file);
  return out;
}

}  // namespace Spume
