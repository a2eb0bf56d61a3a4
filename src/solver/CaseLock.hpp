#pragma once
// One writer per case: spumeRun and spumeGen hold an exclusive lock on
// <case>/.spume.lock while they run, so a second process in the same case
// (which would write the same time directories) stops at once with the
// other's application and pid. The lock is the kernel's (flock): a process that
// dies, even by kill -9, releases it, and the file left behind means nothing.
#include <filesystem>
#include <string>

#include "parallel/Communicator.hpp"

namespace Spume {

class CaseLock {
 public:
  // FatalError naming the process that holds the lock.
  CaseLock(const std::filesystem::path& caseDir, const std::string& application,
           const Communicator& comm = Communicator::world());
  ~CaseLock();
  CaseLock(const CaseLock&) = delete;
  CaseLock& operator=(const CaseLock&) = delete;

 private:
  void take(const std::filesystem::path& caseDir, const std::string& application);
  int fd_ = -1;
};

}  // namespace Spume
