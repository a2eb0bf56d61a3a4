#include "Runs.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

#include "core/error.hpp"
#include "dictionary/Dictionary.hpp"

namespace Spume::study {

namespace {

std::atomic<int> stopSignal{0};
extern "C" void onStopSignal(int s) { stopSignal = s; }

std::uint64_t fnv1a(const std::string& s, std::uint64_t h = 1469598103934665603ull) {
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

bool isTimeName(const std::string& n) {
  char* end = nullptr;
  std::strtod(n.c_str(), &end);
  return !n.empty() && end && *end == '\0';
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// What a copy of the case takes: its dictionaries and any other input, not
// its results (time directories when spumeGen makes the particles, logs,
// postProcessing/, .pvd, an earlier study/).
bool isInput(const fs::directory_entry& e, bool generates) {
  const std::string n = e.path().filename().string();
  if (n.empty() || n[0] == '.' || n == "study" || n == "postProcessing" || n.rfind("log.", 0) == 0) return false;
  if (e.path().extension() == ".pvd") return false;
  if (e.is_directory() && isTimeName(n)) return !generates && n == "0";
  return true;
}

bool generates(const fs::path& caseDir) { return fs::is_regular_file(caseDir / "system" / "particleDict"); }

std::vector<fs::path> inputFiles(const fs::path& base) {
  std::vector<fs::path> files;
  const bool gen = generates(base);
  for (const auto& e : fs::directory_iterator(base)) {
    if (!isInput(e, gen)) continue;
    if (e.is_directory()) {
      for (const auto& f : fs::recursive_directory_iterator(e.path()))
        // The study's own dictionary is no input of a run: editing it must
        // not make every variant new.
        if (f.is_regular_file() && fs::relative(f.path(), base) != fs::path("system/studyDict"))
          files.push_back(fs::relative(f.path(), base));
    } else if (e.is_regular_file()) {
      files.push_back(fs::relative(e.path(), base));
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

double loadAverage() {
  std::ifstream in("/proc/loadavg");
  double l = notAvailable;
  in >> l;
  return l;
}

// The first "--> FATAL" message of a log, its lines joined.
std::string fatalMessage(const fs::path& log) {
  std::ifstream in(log);
  std::string msg;
  bool inMessage = false;
  for (std::string line; std::getline(in, line);) {
    if (!inMessage) {
      const auto at = line.find("--> FATAL");
      if (at == std::string::npos) continue;
      const auto colon = line.find(": ", at);
      msg = colon == std::string::npos ? line.substr(at) : line.substr(colon + 2);
      inMessage = true;
    } else {
      if (line.find_first_not_of(" \t") == std::string::npos) break;
      msg.append(" ").append(line, line.find_first_not_of(" \t"));
    }
  }
  return msg;
}

// The logs of a run in order: those of the parts an interruption ended
// (log.spumeRun.part1, ...), then log.spumeRun.
std::vector<fs::path> runLogs(const fs::path& dir) {
  std::vector<fs::path> logs;
  for (int k = 1; fs::exists(dir / ("log.spumeRun.part" + std::to_string(k))); ++k)
    logs.push_back(dir / ("log.spumeRun.part" + std::to_string(k)));
  logs.push_back(dir / "log.spumeRun");
  return logs;
}

// Steps, median step, time per step, threads and particles from the logs of
// a run (one, or the parts of a run resumed after interruptions).
void readLog(const fs::path& dir, RunResult& r) {
  const auto logs = runLogs(dir);
  std::vector<double> dts;
  for (const auto& log : logs) {
    std::ifstream in(log);
    for (std::string line; std::getline(in, line);) {
      double v = 0;
      if (line.rfind("deltaT = ", 0) == 0) {
        if (std::sscanf(line.c_str(), "deltaT = %lf", &v) == 1) dts.push_back(v);
      } else if (line.rfind("Threads: ", 0) == 0) {
        if (std::sscanf(line.c_str(), "Threads: %lf", &v) == 1) r.threads = v;
      } else if (line.rfind("Time per step: ", 0) == 0) {
        if (std::sscanf(line.c_str(), "Time per step: %lf", &v) == 1) r.msPerStep = v;
      } else if (line.rfind("Starting from time", 0) == 0) {
        const auto close = line.rfind("), ");
        if (close != std::string::npos && std::sscanf(line.c_str() + close + 3, "%lf", &v) == 1) r.particles = v;
      }
    }
  }
  r.steps = static_cast<double>(dts.size());
  // A run in parts: the last part's own figure covers that part only.
  if (logs.size() > 1) r.msPerStep = notAvailable;
  if (!dts.empty()) {
    std::nth_element(dts.begin(), dts.begin() + dts.size() / 2, dts.end());
    r.medianDt = dts[dts.size() / 2];
  }
  if (!std::isfinite(r.msPerStep) && r.steps > 0 && std::isfinite(r.wallTime)) r.msPerStep = 1e3 * r.wallTime / r.steps;
}

void writeResult(const fs::path& dir, const RunResult& r, const std::string& name) {
  std::ostringstream out;
  out << std::setprecision(10) << "status " << r.status << "\n";
  for (const auto& c : costColumns()) out << c.name << " " << r.*c.value << "\n";
  out << "cause " << r.cause << "\n";
  writeAtomically(dir / name, out.str());
}

fs::path executableDir() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : self.parent_path();
}

pid_t spawn(const fs::path& exe, const std::vector<std::string>& args, const fs::path& log, int threads) {
  std::vector<std::string> argv{exe.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  const pid_t pid = fork();
  if (pid < 0) throw FatalError(std::string("cannot start ") + exe.string() + ": " + std::strerror(errno));
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    setenv("OMP_NUM_THREADS", std::to_string(threads).c_str(), 1);
    std::vector<char*> cargv;
    for (auto& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    execv(cargv[0], cargv.data());
    std::fprintf(stderr, "spumeStudy: cannot run %s: %s\n", cargv[0], std::strerror(errno));
    _exit(127);
  }
  return pid;
}

// A fresh copy of the variant's base case with its settings applied.
void prepare(const RunRequest& rq, const std::string& key) {
  const fs::path& dir = rq.dir;
  if (fs::exists(dir)) {
    if (!fs::is_regular_file(dir / "study.inputs") && !fs::is_empty(dir))
      throw FatalError(dir.string() + " exists and was not made by spumeStudy (no study.inputs): move it away");
    fs::remove_all(dir);
  }
  fs::create_directories(dir);
  // Marks the directory as spumeStudy's before anything is copied, so that a
  // copy cut short (a full disk, a signal) is replaced by the next call.
  std::ofstream(dir / "study.inputs") << "incomplete copy\n";
  const fs::path& base = rq.variant.baseCase;
  for (const auto& f : inputFiles(base)) {
    fs::create_directories((dir / f).parent_path());
    fs::copy_file(base / f, dir / f, fs::copy_options::overwrite_existing);
  }
  for (const auto& s : rq.variant.settings) {
    const auto [file, entry] = resolveSetting(dir, s);
    try {
      setEntryInFile(file, entry, s.value);
    } catch (const FatalError& e) {
      throw FatalError(s.where + ": setting " + s.path + " " + s.value + " in variant " + rq.variant.name + ": " +
                       e.what());
    }
  }
  std::ofstream(dir / "study.inputs") << key;
}

}  // namespace

const std::vector<CostColumn>& costColumns() {
  static const std::vector<CostColumn> columns{
      {"particles", &RunResult::particles}, {"steps", &RunResult::steps},       {"medianDt", &RunResult::medianDt},
      {"msPerStep", &RunResult::msPerStep}, {"wallTime", &RunResult::wallTime}, {"maxRssMB", &RunResult::maxRssMB},
      {"threads", &RunResult::threads},     {"load", &RunResult::load}};
  return columns;
}

double RunResult::cost(const std::string& name) const {
  for (const auto& c : costColumns())
    if (name == c.name) return this->*c.value;
  return notAvailable;
}

std::string inputsKey(const Variant& v) {
  // The base case's part, hashed once per case in a call of spumeStudy (its
  // variants and sweep points share it; an STL may be megabytes).
  static std::map<fs::path, std::string> caseKeys;
  auto [it, fresh] = caseKeys.try_emplace(v.baseCase);
  if (fresh) {
    std::ostringstream key;
    key << "case " << v.baseCase.string() << "\n";
    for (const auto& f : inputFiles(v.baseCase))
      key << "file " << f.string() << " " << std::hex << fnv1a(readFile(v.baseCase / f)) << std::dec << "\n";
    it->second = key.str();
  }
  std::string key = it->second;
  for (const auto& s : v.settings) key.append("set ").append(s.path).append(" ").append(s.value).append("\n");
  return key;
}

RunResult readResult(const fs::path& dir, const std::string& name) {
  RunResult r;
  std::ifstream in(dir / name);
  if (!in) return r;
  for (std::string line; std::getline(in, line);) {
    const auto sp = line.find(' ');
    const std::string k = line.substr(0, sp), v = sp == std::string::npos ? "" : line.substr(sp + 1);
    if (k == "status")
      r.status = v;
    else if (k == "cause")
      r.cause = v;
    else
      for (const auto& c : costColumns())
        if (k == c.name) r.*c.value = std::strtod(v.c_str(), nullptr);
  }
  return r;
}

Executor::Executor(int threads, int parallel) {
  const int cores = std::max(1u, std::thread::hardware_concurrency());
  const int total = threads > 0 ? threads : cores;
  parallel_ = std::max(1, std::min(parallel, total));
  threadsPerRun_ = std::max(1, total / parallel_);
  binDir_ = executableDir();
  for (const char* app : {"spumeGen", "spumeRun"})
    if (access((binDir_ / app).c_str(), X_OK) != 0)
      throw FatalError(std::string("spumeStudy runs the ") + app + " beside it, and " + (binDir_ / app).string() +
                       " is not there (build it, or install both)");
  struct sigaction sa {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: wait4 returns to notice the signal
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool Executor::interrupted() { return stopSignal != 0; }
int Executor::interruptSignal() { return stopSignal; }

std::vector<RunResult> Executor::run(const std::vector<RunRequest>& runs) {
  std::vector<RunResult> results(runs.size());
  if (reportOnly_) {
    for (std::size_t i = 0; i < runs.size(); ++i) {
      results[i] = readResult(runs[i].dir);
      results[i].reused = true;
    }
    return results;
  }
  std::vector<std::size_t> queue;
  std::vector<std::string> keys(runs.size());
  std::vector<char> resume(runs.size(), 0);
  // Every pending copy is made before any run starts: a setting that cannot
  // be applied stops the study with nothing run.
  for (std::size_t i = 0; i < runs.size(); ++i) {
    keys[i] = inputsKey(runs[i].variant);
    const fs::path& dir = runs[i].dir;
    RunResult done = readResult(dir);
    const bool sameInputs = readFile(dir / "study.inputs") == keys[i];
    if (done.status != "pending" && sameInputs) {
      done.reused = true;
      results[i] = done;
      continue;
    }
    // A spumeRun that a signal stopped wrote its state: it goes on from there.
    resume[i] = sameInputs && fs::is_regular_file(dir / "study.interrupted");
    queue.push_back(i);
  }
  for (auto i : queue)
    if (!resume[i]) prepare(runs[i], keys[i]);

  const fs::path spumeGen = binDir_ / "spumeGen", spumeRun = binDir_ / "spumeRun";
  struct Running {
    std::size_t index;
    bool generating;
    std::chrono::steady_clock::time_point start;
  };
  std::map<pid_t, Running> running;
  std::size_t next = 0, finished = 0;
  bool forwarded = false;
  const auto report = [&](std::size_t i) {
    const RunResult& r = results[i];
    std::cout << "  [" << ++finished << "/" << queue.size() << "] " << runs[i].variant.name << ": " << r.status;
    if (std::isfinite(r.steps)) std::cout << ", " << r.steps << " steps";
    if (std::isfinite(r.wallTime)) {
      std::ostringstream wall;
      wall << std::fixed << std::setprecision(1) << r.wallTime;
      std::cout << ", " << wall.str() << " s";
    }
    if (!r.cause.empty()) std::cout << " (" << r.cause << ")";
    std::cout << std::endl;
  };
  const auto startRun = [&](std::size_t i) {
    results[i].load = loadAverage();
    results[i].threads = threadsPerRun_;
    const pid_t pid = spawn(spumeRun, {"-case", runs[i].dir.string()}, runs[i].dir / "log.spumeRun", threadsPerRun_);
    running[pid] = {i, false, std::chrono::steady_clock::now()};
  };
  while ((next < queue.size() && !stopSignal) || !running.empty()) {
    while (running.size() < static_cast<std::size_t>(parallel_) && next < queue.size() && !stopSignal) {
      const std::size_t i = queue[next++];
      if (resume[i]) {
        int k = 1;
        while (fs::exists(runs[i].dir / ("log.spumeRun.part" + std::to_string(k)))) ++k;
        fs::rename(runs[i].dir / "log.spumeRun", runs[i].dir / ("log.spumeRun.part" + std::to_string(k)));
        startRun(i);
      } else if (generates(runs[i].dir)) {
        const pid_t pid =
            spawn(spumeGen, {"-case", runs[i].dir.string()}, runs[i].dir / "log.spumeGen", threadsPerRun_);
        running[pid] = {i, true, std::chrono::steady_clock::now()};
      } else {
        startRun(i);
      }
    }
    int status = 0;
    rusage usage{};
    const pid_t pid = wait4(-1, &status, 0, &usage);
    if (pid < 0) {
      if (errno != EINTR) throw FatalError(std::string("waiting for a run: ") + std::strerror(errno));
      if (stopSignal && !forwarded) {
        // A signal from a terminal reaches the runs already; one sent to
        // spumeStudy alone is passed on, so each run writes its state.
        for (const auto& [p, r] : running) kill(p, stopSignal);
        forwarded = true;
        std::cout << "spumeStudy: signal " << stopSignal << ": waiting for the " << running.size()
                  << " running variant(s) to write their state and stop" << std::endl;
      }
      continue;
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const Running job = it->second;
    running.erase(it);
    RunResult& r = results[job.index];
    const fs::path& dir = runs[job.index].dir;
    const bool exited = WIFEXITED(status);
    const int code = exited ? WEXITSTATUS(status) : 0;
    if (job.generating) {
      if (exited && code == 0 && !stopSignal) {
        startRun(job.index);
        continue;
      }
      r.status = stopSignal ? "interrupted" : "failed";
      r.cause = stopSignal ? "" : "spumeGen: " + fatalMessage(dir / "log.spumeGen");
    } else {
      r.wallTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - job.start).count();
      r.maxRssMB = static_cast<double>(usage.ru_maxrss) / 1024.0;
      if (resume[job.index]) {
        // The parts before: their wall time and peak memory.
        const RunResult before = readResult(dir, "study.interrupted");
        if (std::isfinite(before.wallTime)) r.wallTime += before.wallTime;
        if (std::isfinite(before.maxRssMB)) r.maxRssMB = std::max(r.maxRssMB, before.maxRssMB);
      }
      readLog(dir, r);
      if (exited && code == 0) {
        r.status = "completed";
      } else if ((exited && code > 128) || (stopSignal && !exited)) {
        // spumeRun stopped on a signal after writing its state.
        r.status = stopSignal ? "interrupted" : "crashed";
        if (!stopSignal) r.cause = "signal " + std::to_string(code - 128);
      } else if (exited) {
        r.status = "stopped";
        r.cause = fatalMessage(dir / "log.spumeRun");
        if (r.cause.empty()) r.cause = "exit status " + std::to_string(code);
      } else {
        r.status = "crashed";
        r.cause = std::string("killed by signal ") + std::to_string(WTERMSIG(status)) + " (" +
                  strsignal(WTERMSIG(status)) + ")";
      }
    }
    if (r.status != "interrupted") {
      writeResult(dir, r, "study.result");
      fs::remove(dir / "study.interrupted");
    } else if (!job.generating) {
      writeResult(dir, r, "study.interrupted");
    }
    report(job.index);
  }
  for (std::size_t k = next; k < queue.size(); ++k) results[queue[k]].status = "interrupted";
  return results;
}

}  // namespace Spume::study
