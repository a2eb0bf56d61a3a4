#include "core/error.hpp"

#include <iostream>

namespace Spume {

int reportFatal(const std::exception& e, const char* application) {
  std::cerr << '\n';
  if (auto* io = dynamic_cast<const FatalIOError*>(&e)) {
    std::cerr << "--> FATAL IO ERROR: " << io->what() << '\n';
    if (!io->file().empty()) {
      std::cerr << "    file: " << io->file();
      if (io->line() > 0) std::cerr << ", line " << io->line();
      std::cerr << '\n';
    }
  } else if (dynamic_cast<const FatalError*>(&e)) {
    std::cerr << "--> FATAL ERROR: " << e.what() << '\n';
  } else {
    std::cerr << "--> FATAL ERROR (unexpected " << application << " exception): " << e.what() << '\n';
  }
  std::cerr << "\n" << application << ": exiting with status 1\n";
  return 1;
}

void warning(const std::string& message, const std::string& file, int line) {
  std::cerr << "--> WARNING: " << message << '\n';
  if (!file.empty()) {
    std::cerr << "    file: " << file;
    if (line > 0) std::cerr << ", line " << line;
    std::cerr << '\n';
  }
}

}  // namespace Spume
