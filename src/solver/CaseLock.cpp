#include "solver/CaseLock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace Spume {

CaseLock::CaseLock(const std::filesystem::path& caseDir, const std::string& application, const Communicator& comm) {
  // The first rank of a parallel run holds the lock for all; the others
  // learn whether it got it.
  std::string problem;
  if (comm.master()) {
    try {
      take(caseDir, application);
    } catch (const FatalError& e) {
      problem = e.what();
    }
  }
  comm.throwFirst(problem);
}

void CaseLock::take(const std::filesystem::path& caseDir, const std::string& application) {
  const std::filesystem::path file = caseDir / ".spume.lock";
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  // A case on a read-only or foreign file system cannot be locked; the run's
  // first write will say what is wrong with it.
  if (fd_ < 0) return;
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    std::ifstream in(file);
    std::string holder;
    std::getline(in, holder);
    ::close(fd_);
    fd_ = -1;
    if (err != EWOULDBLOCK) return;
    throw FatalError("another process is working in the case " + caseDir.string() + ": " +
                     (holder.empty() ? std::string("(it has not said which)") : holder) +
                     ". Wait for it or stop it; two processes in one case would write the same time directories");
  }
  std::ostringstream who;
  who << application << " (pid " << ::getpid() << ")";
  const std::string text = who.str() + "\n";
  if (::ftruncate(fd_, 0) == 0) {
    [[maybe_unused]] const auto n = ::write(fd_, text.data(), text.size());
  }
}

CaseLock::~CaseLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace Spume
