#pragma once
// Fatal errors. Thrown, caught once in each application's main(), printed in
// OpenFOAM's style and turned into a non-zero exit.
#include <stdexcept>
#include <string>

namespace Spume {

class Entry;
class Dictionary;

class FatalError : public std::runtime_error {
 public:
  explicit FatalError(const std::string& message) : std::runtime_error(message) {}
};

// An error located in an input file: "file: F, line N" is appended when printed.
class FatalIOError : public FatalError {
 public:
  FatalIOError(const std::string& message, std::string file, int line)
      : FatalError(message), file_(std::move(file)), line_(line) {}
  // Located at an entry, or at a dictionary's opening (Dictionary.cpp).
  FatalIOError(const std::string& message, const Entry& where);
  FatalIOError(const std::string& message, const Dictionary& where);
  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  std::string file_;
  int line_;
};

// Print an error caught in main() the way OpenFOAM does and return the exit code.
int reportFatal(const std::exception& e, const char* application);

// Non-fatal messages ("--> WARNING ..."), to stderr.
void warning(const std::string& message, const std::string& file = "", int line = 0);

}  // namespace Spume

namespace Spume {

// An error that every rank of a parallel run found at the same point of the
// run (a divergence agreed on by a reduction): each rank throws it, so the
// ranks can still write the last good state together before they stop. Any
// other error on one rank of a parallel run stops all ranks at once
// (Communicator::abort), since the others may be waiting for it.
class AgreedError : public FatalError {
 public:
  explicit AgreedError(const std::string& message) : FatalError(message) {}
};

}  // namespace Spume
