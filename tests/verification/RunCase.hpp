#pragma once
// What both verification programs do with their copy of a tutorial: spumeGen,
// then spumeRun, each logged to the case, a failure thrown with the log named.
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace verification {

// Wall seconds of spumeRun (spumeGen not counted).
inline double generateAndRun(const std::filesystem::path& c) {
  const auto run = [&](const std::string& app) {
    const std::string log = (c / ("log." + app.substr(0, app.find(' ')))).string();
    const std::string cmd = SPUME_BINARY_DIR "/bin/" + app + " -case " + c.string() + " > " + log + " 2>&1";
    const int status = std::system(cmd.c_str());
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error(app + " failed: see " + log);
  };
  // -clean: the copy may hold a run of the tutorial made in place (./Allrun).
  run("spumeGen -clean");
  const auto t0 = std::chrono::steady_clock::now();
  run("spumeRun");
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace verification
