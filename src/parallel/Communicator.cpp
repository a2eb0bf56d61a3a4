#include "parallel/Communicator.hpp"

#include <cstdlib>
#include <iostream>

#include "core/error.hpp"
#include "registry/PluginLoader.hpp"

namespace Spume {

namespace {
std::unique_ptr<Communicator>& current() {
  static std::unique_ptr<Communicator> c = std::make_unique<Communicator>();
  return c;
}
}  // namespace

void Communicator::abort(int code) const {
  std::cout.flush();
  std::cerr.flush();
  std::_Exit(code);
}

void Communicator::throwFirst(const std::string& mine) const {
  const std::string first = firstMessage(mine);
  if (first.empty()) return;
  if (parallel()) throw AgreedError(first);
  throw FatalError(first);
}

Communicator& Communicator::world() { return *current(); }

void Communicator::useParallel(int* argc, char*** argv) {
  if (current()->parallel()) return;
  PluginLoader::global().load("libparallel.so");
  current() = Table::New("mpi", "", 0, argc, argv);
}

void Communicator::finish() { current().reset(new Communicator()); }

}  // namespace Spume
