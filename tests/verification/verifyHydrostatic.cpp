// Water at rest (issue 3): runs tutorials/<method>/hydrostatic2D in a
// temporary copy of the tutorials and compares the probes' pressure with
// rho g (H - y), H the depth of the water region of the tutorial's
// system/particleDict, rho and g from constant/physicalProperties.
//
// Over the last 0.25 s of the run (every row the probes wrote, i.e. every
// step), per probe: the error of the time-averaged pressure and the RMS of
// the instantaneous error, relative to rho g H (the issue's wording: "within
// 3% of rho g H") and, in brackets, to the local rho g (H - y) (a stricter
// reading, reported, not asserted). Criteria: mean within 3% and
// instantaneous RMS within 8% of rho g H at every probe.
//
// The tutorial's wallPressure sensors (issue 16), over the same window: the
// time mean of their rows (each the mean since the previous row) against
// rho g (H - y) at the sensor's centre, y its height above the floor, within
// 2% of rho g H (and, in brackets, relative to rho g (H - y), reported).
// Every written frame of the same window (issue 16): the RMS of
// p - rho g (H - y) over the fluid particles of the lower 80 % of the
// column, within 8 % of rho g H in each frame.
// Exit status 0 when all hold.
//
// usage: verifyHydrostatic <mps|wcsph> [-endTime T] [-boundary dynamic|adami] [-solver cg|amg|...]
//                          [-source numberDensity|mixed|...] [-gamma G] [-tutorials dir] [-keep]
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "RunCase.hpp"
#include "dictionary/Dictionary.hpp"
#include "io/TimeDirectory.hpp"
#include "particles/ParticleSet.hpp"

namespace fs = std::filesystem;

namespace {

constexpr double window = 0.25;  // s averaged at the end of the run
constexpr double meanLimit = 0.03, rmsLimit = 0.08;
constexpr double sensorLimit = 0.02;
constexpr double frameLimit = 0.08, frameDepth = 0.8;  // the lower 80 % of the column

// Rows of the probes file: time, then one value per probe.
std::vector<std::vector<double>> readRows(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    std::vector<double> v;
    for (std::string w; ss >> w;) v.push_back(w == "nan" ? NAN : std::stod(w));
    rows.push_back(std::move(v));
  }
  return rows;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: verifyHydrostatic <mps|wcsph> [-endTime T] [-boundary dynamic|adami] [-solver cg|amg|...] "
                 "[-source numberDensity|mixed|...] [-gamma G] [-tutorials dir] [-keep]\n";
    return 2;
  }
  const std::string method = argv[1];
  const std::string tutorialMethod = method == "wcsph" ? "sph" : method;
  std::string endTime, boundary, solver, source, gamma;
  fs::path tutorials = SPUME_SOURCE_DIR "/tutorials";
  bool keep = false;
  for (int i = 2; i < argc; ++i) {
    const std::string option = argv[i];
    if (option == "-endTime" && i + 1 < argc)
      endTime = argv[++i];
    else if (option == "-boundary" && i + 1 < argc)
      boundary = argv[++i];
    else if (option == "-solver" && i + 1 < argc)
      solver = argv[++i];
    else if (option == "-source" && i + 1 < argc)
      source = argv[++i];
    else if (option == "-gamma" && i + 1 < argc)
      gamma = argv[++i];
    else if (option == "-tutorials" && i + 1 < argc)
      tutorials = argv[++i];
    else if (option == "-keep")
      keep = true;
    else {
      std::cerr << "verifyHydrostatic: unknown option " << option << "\n";
      return 2;
    }
  }
  try {
    const fs::path work =
        fs::temp_directory_path() / ("spumeVerifyHydrostatic_" + method + "_" + std::to_string(getpid()));
    fs::remove_all(work);
    fs::copy(tutorials, work, fs::copy_options::recursive);
    const fs::path c = work / tutorialMethod / "hydrostatic2D";
    for (const auto& e : fs::directory_iterator(c))
      if (std::isdigit(e.path().filename().string()[0])) fs::remove_all(e.path());
    fs::remove_all(c / "postProcessing");
    if (!endTime.empty()) Spume::setEntryInFile(c / "system" / "controlDict", "endTime", endTime);
    if (method != tutorialMethod) Spume::setEntryInFile(c / "system" / "controlDict", "solver", method);
    if (!boundary.empty()) Spume::setEntryInFile(c / "system" / "schemes", "boundary/type", boundary);
    // mps: the pressure equation's linear solver.
    if (!solver.empty()) Spume::setEntryInFile(c / "system" / "solution", "p/solver", solver);
    // mps: the pressure equation's source term.
    if (!source.empty()) Spume::setEntryInFile(c / "system" / "schemes", "sourceTerm/type", source);
    if (!gamma.empty()) Spume::setEntryInFile(c / "system" / "schemes", "sourceTerm/gamma", gamma);

    const double wall = verification::generateAndRun(c);

    const auto props = Spume::Dictionary::fromFile(c / "constant" / "physicalProperties");
    const double rho = props.get<double>("rho"), g = props.get<Spume::Vec3>("g").norm();
    const auto geometry = Spume::Dictionary::fromFile(c / "system" / "particleDict");
    const auto& water = geometry.subDict("regions").subDict("water");
    const double H = water.get<Spume::Vec3>("max")[1] - water.get<Spume::Vec3>("min")[1];
    const double bottom = water.get<Spume::Vec3>("min")[1];
    const auto control = Spume::Dictionary::fromFile(c / "system" / "controlDict");
    const auto probes = control.subDict("functions").subDict("bottom").get<std::vector<Spume::Vec3>>("probeLocations");

    const auto rows = readRows(c / "postProcessing" / "bottom" / "0" / "p.dat");
    if (rows.empty()) throw std::runtime_error("the probes wrote no row");
    const double tEnd = rows.back()[0];
    std::string steps = "?";
    {
      std::ifstream log(c / "log.spumeRun");
      for (std::string line; std::getline(log, line);)
        if (line.rfind("Steps: ", 0) == 0) steps = line.substr(7);
    }
    std::printf("hydrostatic 2D, %s%s%s: H = %g m, end time %g s, %s steps, wall %.1f s\n", method.c_str(),
                boundary.empty() ? "" : ", boundary ", boundary.c_str(), H, tEnd, steps.c_str(), wall);
    std::printf(
        "  over the last %g s: mean error and instantaneous RMS error, relative to rho g H "
        "[to rho g (H - y)]; limits %g%% and %g%% of rho g H\n",
        window, 100 * meanLimit, 100 * rmsLimit);
    bool ok = tEnd > window;
    for (std::size_t k = 0; k < probes.size(); ++k) {
      const double y = probes[k][1] - bottom, exact = rho * g * (H - y), scale = rho * g * H;
      double sum = 0, sum2 = 0;
      long count = 0;
      for (const auto& r : rows) {
        if (r[0] < tEnd - window || r.size() <= k + 1) continue;
        const double e = r[k + 1] - exact;  // a nan makes the probe fail
        sum += e;
        sum2 += e * e;
        ++count;
      }
      const double mean = count ? sum / count : NAN, rms = count ? std::sqrt(sum2 / count) : NAN;
      const bool pass = std::abs(mean) <= meanLimit * scale && rms <= rmsLimit * scale;
      ok = ok && pass;
      std::printf("  probe %zu y = %-6g p = %7.1f Pa: mean %+6.2f%% [%+6.2f%%], rms %6.2f%% [%6.2f%%]  %s\n", k, y,
                  exact, 100 * mean / scale, 100 * mean / exact, 100 * rms / scale, 100 * rms / exact,
                  pass ? "ok" : "FAIL");
    }
    int sensors = 0;
    for (const auto& e : control.subDict("functions").entries()) {
      if (!e->isDict() || e->dict().get<std::string>("type") != "wallPressure") continue;
      ++sensors;
      const double y = e->dict().get<Spume::Vec3>("centre")[1] - bottom, exact = rho * g * (H - y);
      const auto sensorRows = readRows(c / "postProcessing" / e->keyword() / "0" / "wallPressure.dat");
      double integral = 0, span = 0;
      for (std::size_t r = 1; r < sensorRows.size(); ++r) {
        if (sensorRows[r][0] <= tEnd - window) continue;
        const double dt = sensorRows[r][0] - sensorRows[r - 1][0];
        integral += sensorRows[r][1] * dt;
        span += dt;
      }
      const double mean = span > 0 ? integral / span : NAN;
      const double scale = rho * g * H;
      const bool pass = std::abs(mean - exact) <= sensorLimit * scale;
      ok = ok && pass;
      std::printf(
          "  wallPressure %-8s y = %-6g p = %7.1f Pa: time mean %7.1f Pa, %+6.2f%% [%+6.2f%%] (limit %g%%)  %s\n",
          e->keyword().c_str(), y, exact, mean, 100 * (mean - exact) / scale, 100 * (mean - exact) / exact,
          100 * sensorLimit, pass ? "ok" : "FAIL");
    }
    // Every frame of the window: the particles as written.
    int frames = 0;
    for (const auto& d : Spume::listTimeDirectories(c)) {
      if (d.time < tEnd - window - 1e-9) continue;
      const Spume::ParticleSet set = Spume::readTimeDirectory(c / d.name);
      const auto& names = set.typeNames();
      const auto fluid = std::find(names.begin(), names.end(), "fluid") - names.begin();
      const auto& x = set.positions();
      const auto& type = set.types();
      const auto& p = set.field<Spume::scalar>("p");
      double sum2 = 0;
      long count = 0;
      for (std::size_t i = 0; i < set.size(); ++i) {
        const double y = x[i][1] - bottom;
        if (type[i] != fluid || y > frameDepth * H) continue;
        const double e = p[i] - rho * g * (H - y);
        sum2 += e * e;
        ++count;
      }
      const double rms = count ? std::sqrt(sum2 / count) / (rho * g * H) : NAN;
      const bool pass = rms <= frameLimit;
      ok = ok && pass;
      ++frames;
      std::printf("  frame %-6s %5ld fluid particles below %g H: rms %6.2f%% of rho g H (limit %g%%)  %s\n",
                  d.name.c_str(), count, frameDepth, 100 * rms, 100 * frameLimit, pass ? "ok" : "FAIL");
    }
    if (frames < 2) {
      std::printf("  fewer than two frames written in the last %g s\n", window);
      ok = false;
    }
    if (sensors == 0) {
      std::printf("  no wallPressure sensor in the tutorial\n");
      ok = false;
    }
    std::printf("%s\n", ok ? "PASS" : "FAIL");
    if (ok && !keep)
      fs::remove_all(work);
    else
      std::printf("case kept in %s\n", c.c_str());
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "verifyHydrostatic: " << e.what() << "\n";
    return 1;
  }
}
