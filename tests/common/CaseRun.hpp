#pragma once
// What the end-to-end tests share: copy a case of tests/cases to a fresh
// temporary directory, change an entry of one of its dictionaries, run an
// application (spumeGen, spumeRun) on it and keep its exit code and output.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace Spume::test {

namespace fs = std::filesystem;

// The applications of this build: bin + "spumeRun".
inline const std::string bin = SPUME_BINARY_DIR "/bin/";
inline const std::string pluginDir = SPUME_BINARY_DIR "/lib/spume";
inline const std::string testPluginDir = SPUME_BINARY_DIR "/lib/spume-test";

inline std::string slurp(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct RunResult {
  int code;         // exit code; -1 if killed by a signal, 124 if the time limit stopped it
  std::string out;  // stdout (with stderr interleaved when RunOptions::mergeStderr)
  std::string err;
};

struct RunOptions {
  std::string env;           // extra "NAME=value ..." assignments
  bool mergeStderr = false;  // stderr into out, in the order written
  std::string pluginPath = pluginDir;
  int timeLimit = 0;  // seconds; 0: none. A hang then fails the test instead of stalling ctest.
  static RunOptions limited(int seconds) {
    RunOptions o;
    o.timeLimit = seconds;
    return o;
  }
};

// `command -case caseDir`, its output in caseDir/log.out and log.err.
inline RunResult runInCase(const std::string& command, const fs::path& caseDir, const RunOptions& o = {}) {
  const fs::path out = caseDir / "log.out", err = caseDir / "log.err";
  std::string full = "SPUME_PLUGIN_PATH=" + o.pluginPath + " " + o.env + " ";
  if (o.timeLimit > 0) full += "timeout -k 5 " + std::to_string(o.timeLimit) + " ";
  full += command + " -case " + caseDir.string() + " > " + out.string();
  full += o.mergeStderr ? " 2>&1" : " 2> " + err.string();
  const int status = std::system(full.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), o.mergeStderr ? std::string() : slurp(err)};
}

// A copy of tests/cases/<source> as <tmp>/<group>_<pid>/<name>, replacing an
// older copy of that name.
inline fs::path copyCase(const std::string& source, const std::string& name, const std::string& group) {
  const fs::path dir = fs::temp_directory_path() / (group + "_" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  fs::copy(fs::path(SPUME_SOURCE_DIR) / "tests" / "cases" / source, dir, fs::copy_options::recursive);
  return dir;
}

// Replace the value of `key value;` or `key { ... }` at the start of a line
// of a dictionary file (the first such entry; a sub-dictionary is replaced
// up to its closing brace, so give `value` with braces). A missing key fails
// the test.
inline void setEntry(const fs::path& file, const std::string& key, const std::string& value) {
  std::string text(1, '\n');  // a key on the first line is at the start of a line too
  text += slurp(file);
  std::size_t pos = 0;
  while ((pos = text.find("\n" + key, pos)) != std::string::npos) {
    const std::size_t after = pos + 1 + key.size();
    if (after < text.size() && (text[after] == ' ' || text[after] == '\t' || text[after] == '{')) break;
    ++pos;
  }
  ASSERT_NE(pos, std::string::npos) << key << " in " << file;
  const std::size_t valueStart = text.find_first_not_of(" \t", pos + 1 + key.size());
  std::size_t end = std::string::npos;  // one past the replaced text
  if (valueStart != std::string::npos && text[valueStart] == '{') {
    int depth = 0;
    for (std::size_t i = valueStart; i < text.size() && end == std::string::npos; ++i) {
      if (text[i] == '{') ++depth;
      if (text[i] == '}' && --depth == 0) end = i + 1;
    }
  } else {
    end = text.find(';', pos);  // the ';' stays
  }
  ASSERT_NE(end, std::string::npos) << key << " in " << file;
  text.replace(pos + 1, end - pos - 1, key + " " + value);
  std::ofstream(file) << text.substr(1);
}

}  // namespace Spume::test
