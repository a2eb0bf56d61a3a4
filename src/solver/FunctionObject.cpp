#include "solver/FunctionObject.hpp"

#include "core/error.hpp"
#include "parallel/Communicator.hpp"

namespace Spume {

FunctionObject::FunctionObject(const std::string& name, const Dictionary&, Case& c)
    : name_(name), case_(c), startTimeName_(Time::timeName(c.time().value())) {}

std::filesystem::path FunctionObject::outputDir() const {
  auto dir = case_.path() / "postProcessing" / name_ / startTimeName_;
  if (Communicator::world().master()) std::filesystem::create_directories(dir);
  return dir;
}

void FunctionObject::serialOnly(const Dictionary& dict, const std::string& type) const {
  if (!Communicator::world().parallel()) return;
  throw AgreedError("function object '" + name_ + "' (" + dict.file() + ", line " + std::to_string(dict.line()) +
                    "): type " + type +
                    " does not run in parallel yet (spumeRun -parallel); remove it or run without "
                    "-parallel");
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
