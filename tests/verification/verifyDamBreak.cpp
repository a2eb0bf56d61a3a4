// Dam break 2D against Martin & Moyce (1952), tests/data/martinMoyce1952_a2.25in.csv:
// runs tutorials/<method>/damBreak2D at l0 = a / <resolution> in a temporary
// copy of the tutorials, reads the surge front Z(T) and compares it with the
// experiment over 1 <= T <= 3.
//
// Criteria (issue 3): the experiment's gate opened with a delay, so one time
// shift |s| <= 0.3 in T is allowed (Z_exp(T) against Z_sim(T - s), the s that
// minimises the largest error); after the shift the largest relative error is
// within 5%, and the front speed dZ/dT (least-squares slope over
// 1.5 <= T <= 3) within 10% of the experiment's. The unshifted error is
// reported too. Exit status 0 when every criterion holds.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "dictionary/Dictionary.hpp"

namespace fs = std::filesystem;
using Curve = std::vector<std::pair<double, double>>;

namespace {

constexpr double a = 0.05715;  // column width, 2.25 in

Curve readColumns(const fs::path& file, char sep, int tCol, int zCol) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  Curve c;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#' || !(std::isdigit(line[0]) || line[0] == '-' || line[0] == '.')) continue;
    std::replace(line.begin(), line.end(), sep, ' ');
    std::istringstream ss(line);
    std::vector<double> v;
    for (std::string w; ss >> w;) v.push_back(w == "nan" ? NAN : std::stod(w));
    if (static_cast<int>(v.size()) > std::max(tCol, zCol) && std::isfinite(v[zCol])) c.emplace_back(v[tCol], v[zCol]);
  }
  return c;
}

double interpolate(const Curve& c, double t) {
  if (c.empty() || t < c.front().first || t > c.back().first) return NAN;
  auto it = std::lower_bound(c.begin(), c.end(), std::make_pair(t, -1e300));
  if (it == c.begin()) return it->second;
  auto prev = it - 1;
  const double f = (t - prev->first) / (it->first - prev->first);
  return prev->second + f * (it->second - prev->second);
}

double maxError(const Curve& sim, const Curve& exp, double shift) {
  double e = 0;
  for (const auto& [T, Z] : exp) {
    if (T < 1 || T > 3) continue;
    const double zs = interpolate(sim, T - shift);
    if (!std::isfinite(zs)) return INFINITY;
    e = std::max(e, std::abs(zs - Z) / Z);
  }
  return e;
}

double slope(const Curve& c, double t0, double t1, double shift) {
  double n = 0, st = 0, sz = 0, stt = 0, stz = 0;
  for (const auto& [T, Z] : c) {
    const double t = T + shift;
    if (t < t0 || t > t1) continue;
    n += 1;
    st += t;
    sz += Z;
    stt += t * t;
    stz += t * Z;
  }
  return (n * stz - st * sz) / (n * stt - st * st);
}

int run(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: verifyDamBreak <mps|explicitMps|sph> <resolution a/l0>\n";
    return 2;
  }
  const std::string method = argv[1];
  const int resolution = std::stoi(argv[2]);
  const std::string tutorialMethod = method == "explicitMps" ? "mps" : method;
  try {
    const fs::path work = fs::temp_directory_path() / ("spumeVerify_" + method + std::to_string(resolution) + "_" +
                                                       std::to_string(getpid()));
    fs::remove_all(work);
    fs::copy(SPUME_SOURCE_DIR "/tutorials", work, fs::copy_options::recursive);
    const fs::path c = work / tutorialMethod / "damBreak2D";
    for (const auto& e : fs::directory_iterator(c))
      if (std::isdigit(e.path().filename().string()[0])) fs::remove_all(e.path());
    fs::remove_all(c / "postProcessing");
    char l0[64];
    std::snprintf(l0, sizeof l0, "%.10g", a / resolution);
    Spume::setEntryInFile(c / "system" / "particleDict", "l0", l0);
    if (method == "explicitMps") Spume::setEntryInFile(c / "system" / "controlDict", "solver", "explicitMps");
    const std::string bin = SPUME_BINARY_DIR "/bin/";
    const std::string caseArg = " -case " + c.string();
    if (run(bin + "spumeGen" + caseArg + " > " + (c / "log.spumeGen").string() + " 2>&1") != 0)
      throw std::runtime_error("spumeGen failed: see " + (c / "log.spumeGen").string());
    const auto t0 = std::chrono::steady_clock::now();
    if (run(bin + "spumeRun" + caseArg + " > " + (c / "log.spumeRun").string() + " 2>&1") != 0)
      throw std::runtime_error("spumeRun failed: see " + (c / "log.spumeRun").string());
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    const Curve exp = readColumns(SPUME_TEST_DATA_DIR "/martinMoyce1952_a2.25in.csv", ',', 0, 1);
    Curve sim;
    for (const auto& [t, z] : readColumns(c / "postProcessing" / "front" / "0" / "surgeFront.dat", ' ', 3, 2))
      sim.emplace_back(t, z);
    if (sim.size() < 10) throw std::runtime_error("surgeFront.dat has too few rows");

    const double unshifted = maxError(sim, exp, 0);
    double best = INFINITY, shift = 0;
    for (int k = -60; k <= 60; ++k) {
      const double s = k * 0.005;
      const double e = maxError(sim, exp, s);
      if (e < best) {
        best = e;
        shift = s;
      }
    }
    const double speedExp = slope(exp, 1.5, 3, 0), speedSim = slope(sim, 1.5, 3, shift);
    const double speedErr = std::abs(speedSim - speedExp) / speedExp;
    std::string steps = "?";
    {
      std::ifstream log(c / "log.spumeRun");
      for (std::string line; std::getline(log, line);)
        if (line.rfind("Steps: ", 0) == 0) steps = line.substr(7);
    }
    std::printf("dam break 2D, %s, l0 = a/%d: %s steps, wall %.1f s\n", method.c_str(), resolution, steps.c_str(),
                wall);
    std::printf("  largest error over 1 <= T <= 3: unshifted %.1f%%, with shift s = %+.3f: %.1f%% (limit 5%%)\n",
                100 * unshifted, shift, 100 * best);
    std::printf("  front speed dZ/dT over 1.5 <= T <= 3: %.3f vs experiment %.3f, %.1f%% (limit 10%%)\n", speedSim,
                speedExp, 100 * speedErr);
    const bool ok = best <= 0.05 && speedErr <= 0.10 && std::abs(shift) <= 0.3;
    std::printf("%s\n", ok ? "PASS" : "FAIL");
    if (ok) fs::remove_all(work);
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "verifyDamBreak: " << e.what() << "\n";
    return 1;
  }
}
