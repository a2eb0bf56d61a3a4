// The MARIN dam break (Buchner 2002) against the experiment's pressure at
// sensor P1, tests/data/buchner2002_P1.csv: runs tutorials/<method>/
// marinDamBreak2D at l0 = H / <resolution> in a temporary copy of the
// tutorials and reads its wallPressure sensors, P1 (a row every step) and
// P1sampled (a row every millisecond, each the mean since the last), in
// T = t sqrt(g/H) and P = p/(rho g H).
//
// Figures (issue 16), each against the experiment's, read alike from it:
// - impact: the first T at which P reaches 0.2 (linear between rows),
//   within 3 %;
// - plateau: the time mean of P over 3 <= T <= 5, within 10 %;
// - peak: the largest centred 0.01 s moving average of P before T = 4,
//   within 15 %;
// - sampling: the same peak from P1sampled differs from P1's by at most 1 %,
//   both taken over the windows that start at P1sampled's rows (a window
//   between rows would split a row of P1sampled, whose mean says nothing of
//   how its interval was spread, and the impact's acoustic spikes are
//   shorter than a row).
// The moving average is taken from the time integral of the rows, each the
// sensor's mean since the previous row, so that both sensors give it alike.
// -require lists the figures whose failure fails the run (default all);
// the others are reported. The last line, "RESULT key=value ...", gives the
// cost and the errors.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <set>

#include "Curves.hpp"
#include "RunCase.hpp"
#include "dictionary/Dictionary.hpp"

namespace fs = std::filesystem;
using verification::Curve;

namespace {

constexpr double H = 0.6;

// The running integral of a sensor's rows (t_i, mean over (t_{i-1}, t_i]),
// linear between the row times.
Curve integral(const Curve& rows) {
  Curve I;
  if (rows.empty()) return I;
  double sum = 0;
  I.emplace_back(rows.front().first, 0);
  for (std::size_t k = 1; k < rows.size(); ++k) {
    sum += rows[k].second * (rows[k].first - rows[k - 1].first);
    I.emplace_back(rows[k].first, sum);
  }
  return I;
}

// The same for a curve given by its points (the experiment): trapezoids.
Curve integralOfPoints(const Curve& c) {
  Curve I;
  if (c.empty()) return I;
  double sum = 0;
  I.emplace_back(c.front().first, 0);
  for (std::size_t k = 1; k < c.size(); ++k) {
    sum += 0.5 * (c[k].second + c[k - 1].second) * (c[k].first - c[k - 1].first);
    I.emplace_back(c[k].first, sum);
  }
  return I;
}

double windowMean(const Curve& I, double t0, double t1) {
  return (verification::interpolate(I, t1) - verification::interpolate(I, t0)) / (t1 - t0);
}

// The largest centred moving average of width w (in T) with its centre in
// [t0, t1], on a grid of w/40.
double peak(const Curve& I, double w, double t0, double t1) {
  double best = -INFINITY;
  for (double t = t0; t <= t1; t += w / 40) {
    const double m = windowMean(I, t - w / 2, t + w / 2);
    if (std::isfinite(m)) best = std::max(best, m);
  }
  return best;
}

// The largest moving average of width w over the windows [t, t + w] that
// start at the times of `starts` with centres in [t0, t1].
double alignedPeak(const Curve& I, const Curve& starts, double w, double t0, double t1) {
  double best = -INFINITY;
  for (const auto& row : starts) {
    const double t = row.first;
    if (t + w / 2 < t0 || t + w / 2 > t1) continue;
    const double m = windowMean(I, t, t + w);
    if (std::isfinite(m)) best = std::max(best, m);
  }
  return best;
}

// The first T at which the curve reaches `level`, linear between points.
double firstCrossing(const Curve& c, double level) {
  for (std::size_t k = 1; k < c.size(); ++k)
    if (c[k - 1].second < level && c[k].second >= level)
      return c[k - 1].first +
             (level - c[k - 1].second) / (c[k].second - c[k - 1].second) * (c[k].first - c[k - 1].first);
  return NAN;
}

Curve dimensionless(const Curve& rows, double rho, double g) {
  Curve out;
  const double tScale = std::sqrt(g / H), pScale = rho * g * H;
  for (const auto& [t, p] : rows) out.emplace_back(t * tScale, p / pScale);
  return out;
}

struct Figures {
  double impact, plateau, peak;
};

Figures figures(const Curve& P, const Curve& I, double window) {
  return {firstCrossing(P, 0.2), windowMean(I, 3, 5), peak(I, window, 2, 4)};
}

}  // namespace

int main(int argc, char** argv) {
  const std::string usage =
      "usage: verifyMarin <mps|wcsph> <resolution H/l0> [-require impact,plateau,peak,sampling] [-soundSpeed k]\n"
      "                   [-keep dir] [-tutorials dir] [-case dir]\n"
      "  -require     the figures whose failure fails the run (default: all four)\n"
      "  -soundSpeed  wcsph: c0 = k sqrt(g H) instead of the tutorial's\n"
      "  -keep dir    copy the logs and postProcessing/ of the run into dir\n"
      "  -tutorials dir  run the case from this copy of tutorials/\n"
      "  -case dir    no run: the figures of the run already made in dir (a case kept by an earlier call)\n";
  if (argc < 3 || argc % 2 == 0) {
    std::cerr << usage;
    return 2;
  }
  const std::string method = argv[1] == std::string("sph") ? "wcsph" : argv[1];
  if (method != "mps" && method != "wcsph") {
    std::cerr << "verifyMarin: unknown method '" << argv[1] << "'\n" << usage;
    return 2;
  }
  const int resolution = std::stoi(argv[2]);
  std::set<std::string> required = {"impact", "plateau", "peak", "sampling"};
  std::string keep, soundSpeed, existing, tutorials = SPUME_SOURCE_DIR "/tutorials";
  for (int i = 3; i < argc; i += 2) {
    const std::string option = argv[i], value = argv[i + 1];
    if (option == "-require") {
      required.clear();
      std::stringstream ss(value);
      for (std::string w; std::getline(ss, w, ',');) {
        if (w != "impact" && w != "plateau" && w != "peak" && w != "sampling") {
          std::cerr << "verifyMarin: unknown figure '" << w << "'\n" << usage;
          return 2;
        }
        required.insert(w);
      }
    } else if (option == "-soundSpeed") {
      soundSpeed = value;
    } else if (option == "-keep") {
      keep = value;
    } else if (option == "-case") {
      existing = value;
    } else if (option == "-tutorials") {
      tutorials = value;
    } else {
      std::cerr << "verifyMarin: unknown option '" << option << "'\n" << usage;
      return 2;
    }
  }
  const std::string tutorialMethod = method == "wcsph" ? "sph" : "mps";
  try {
    const fs::path work = existing.empty()
                              ? fs::temp_directory_path() / ("spumeVerifyMarin_" + method + std::to_string(resolution) +
                                                             "_" + std::to_string(getpid()))
                              : fs::path();
    const fs::path c = existing.empty() ? work / tutorialMethod / "marinDamBreak2D" : fs::path(existing);
    if (existing.empty()) {
      fs::remove_all(work);
      fs::create_directories(work / tutorialMethod);
      fs::copy(fs::path(tutorials) / tutorialMethod / "marinDamBreak2D", c, fs::copy_options::recursive);
      for (const auto& e : fs::directory_iterator(c))
        if (std::isdigit(e.path().filename().string()[0])) fs::remove_all(e.path());
      fs::remove_all(c / "postProcessing");
    }
    const auto props = Spume::Dictionary::fromFile(c / "constant" / "physicalProperties");
    const double rho = props.get<double>("rho"), g = props.get<Spume::Vec3>("g").norm();
    double wall = NAN;
    std::string failure;
    if (existing.empty()) {
      char text[64];
      std::snprintf(text, sizeof text, "%.10g", H / resolution);
      Spume::setEntryInFile(c / "system" / "particleDict", "l0", text);
      if (!soundSpeed.empty()) {
        std::snprintf(text, sizeof text, "%.6g", std::stod(soundSpeed) * std::sqrt(g * H));
        Spume::setEntryInFile(c / "constant" / "physicalProperties", "soundSpeed", text);
      }
      try {
        wall = verification::generateAndRun(c);
      } catch (const std::exception& e) {
        failure = e.what();  // a run that stops is a result too: its figures up to the stop
      }
    }

    const Curve exp = verification::readColumns(SPUME_TEST_DATA_DIR "/buchner2002_P1.csv", ',', 0, 1);
    const double window = 0.01 * std::sqrt(g / H);
    const Figures e = figures(exp, integralOfPoints(exp), window);
    const fs::path pp = c / "postProcessing";
    const Curve P = dimensionless(verification::readColumns(pp / "P1" / "0" / "wallPressure.dat", ' ', 0, 1), rho, g);
    const Curve Ps =
        dimensionless(verification::readColumns(pp / "P1sampled" / "0" / "wallPressure.dat", ' ', 0, 1), rho, g);
    const Figures s = figures(P, integral(P), window);
    const double sampledPeak = alignedPeak(integral(Ps), Ps, window, 2, 4);
    const double stepPeak = alignedPeak(integral(P), Ps, window, 2, 4);

    std::map<std::string, double> err = {{"impact", std::abs(s.impact - e.impact) / e.impact},
                                         {"plateau", std::abs(s.plateau - e.plateau) / e.plateau},
                                         {"peak", std::abs(s.peak - e.peak) / e.peak},
                                         {"sampling", std::abs(sampledPeak - stepPeak) / std::abs(stepPeak)}};
    const std::map<std::string, double> limit = {
        {"impact", 0.03}, {"plateau", 0.10}, {"peak", 0.15}, {"sampling", 0.01}};
    const fs::path runLog = c / "log.spumeRun";
    const std::string steps = verification::lastValue(runLog, "Steps: ");
    const double dt = verification::median(verification::stepSizes(runLog));
    const std::string fluidText = verification::lastValue(c / "log.spumeGen", "  fluid ");
    const std::string fluid = fluidText == "nan" ? fluidText : std::to_string(std::stol(fluidText));

    std::printf("MARIN dam break 2D, %s, l0 = H/%d: %s fluid particles, %s steps, median dt %.3g s, wall %.1f s\n",
                method.c_str(), resolution, fluid.c_str(), steps.c_str(), dt, wall);
    if (!failure.empty()) {
      const std::string cause = verification::lastValue(runLog, "--> FATAL ERROR: ");
      std::printf("  the run stopped (%s): %s\n", failure.c_str(), cause.c_str());
    }
    std::printf("  impact T (P = 0.2): %.3f vs %.3f\n", s.impact, e.impact);
    std::printf("  plateau mean P over 3 <= T <= 5: %.3f vs %.3f\n", s.plateau, e.plateau);
    std::printf(
        "  first peak (0.01 s moving average): %.3f vs %.3f; on the 1 ms rows' windows %.3f, sampled every 1 ms %.3f\n",
        s.peak, e.peak, stepPeak, sampledPeak);
    bool ok = failure.empty();
    for (const auto& [name, value] : err) {
      const bool pass = std::isfinite(value) && value <= limit.at(name);
      const bool req = required.count(name) > 0;
      if (req && !pass) ok = false;
      std::printf("  %-8s error %6.1f%% (limit %.0f%%) %s%s\n", name.c_str(), 100 * value, 100 * limit.at(name),
                  pass ? "pass" : "FAIL", req ? "" : " (reported, not required)");
    }
    std::printf("%s\n", ok ? "PASS" : "FAIL");
    if (!keep.empty()) {
      fs::create_directories(keep);
      for (const char* f : {"log.spumeGen", "log.spumeRun"})
        if (fs::exists(c / f)) fs::copy_file(c / f, fs::path(keep) / f, fs::copy_options::overwrite_existing);
      fs::copy(pp, fs::path(keep) / "postProcessing",
               fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    }
    if (!ok && existing.empty()) std::printf("case kept in %s\n", c.string().c_str());
    std::printf(
        "RESULT method=%s resolution=%d fluid=%s steps=%s dt=%.4g wall=%.2f impact=%.4f plateau=%.4f peak=%.4f "
        "sampledPeak=%.4f impactError=%.4f plateauError=%.4f peakError=%.4f samplingError=%.4f stopped=%d pass=%d\n",
        method.c_str(), resolution, fluid.c_str(), steps.c_str(), dt, wall, s.impact, s.plateau, s.peak, sampledPeak,
        err["impact"], err["plateau"], err["peak"], err["sampling"], failure.empty() ? 0 : 1, ok ? 1 : 0);
    if (ok && existing.empty()) fs::remove_all(work);
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "verifyMarin: " << e.what() << "\n";
    return 1;
  }
}
