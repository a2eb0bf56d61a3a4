// spumeReconstruct: joins the pieces of a parallel run's time directories
// (fluid_0.vtp, fluid_1.vtp, ... and fluid.pvtp) into serial ones (fluid.vtp),
// the particles of each set in the order of their ids. The directory is
// replaced atomically, so an interrupted reconstruction leaves it whole.
// A serial directory starts a parallel run and a parallel one a serial run
// without it (spumeRun reads either); this is for tools that read one file
// per set.
#include <algorithm>
#include <cstring>
#include <iostream>
#include <numeric>

#include "core/buildConfig.hpp"
#include "core/error.hpp"
#include "io/TimeDirectory.hpp"
#include "solver/CaseLock.hpp"

namespace fs = std::filesystem;

static void usage() {
  std::cout << "Usage: spumeReconstruct [-case DIR] [-latestTime | -time NAME] [-help]\n"
               "  Joins the per-rank pieces of the time directories a parallel run wrote\n"
               "  (spumeRun -parallel) into one file per particle set, as a serial run writes\n"
               "  them. Default: every such directory of the case.\n";
}

int main(int argc, char** argv) {
  std::string caseDir = ".", only;
  bool latest = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "-case") && i + 1 < argc) {
      caseDir = argv[++i];
    } else if (!std::strcmp(argv[i], "-time") && i + 1 < argc) {
      only = argv[++i];
    } else if (!std::strcmp(argv[i], "-latestTime")) {
      latest = true;
    } else if (!std::strcmp(argv[i], "-help") || !std::strcmp(argv[i], "--help")) {
      usage();
      return 0;
    } else {
      std::cerr << "spumeReconstruct: unknown or incomplete argument '" << argv[i] << "'\n";
      usage();
      return 1;
    }
  }
  try {
    Spume::CaseLock lock(caseDir, "spumeReconstruct");
    auto times = Spume::listTimeDirectories(caseDir);
    if (latest && !times.empty()) times.erase(times.begin(), times.end() - 1);
    if (!only.empty()) {
      times.erase(std::remove_if(times.begin(), times.end(), [&](const auto& t) { return t.name != only; }),
                  times.end());
      if (times.empty()) throw Spume::FatalError("no time directory '" + only + "' in " + caseDir);
    }
    int joined = 0;
    for (const auto& t : times) {
      const fs::path dir = fs::path(caseDir) / t.name;
      Spume::Dictionary state;
      Spume::ParticleSet p = Spume::readTimeDirectory(dir, &state);
      if (!state.found("pieces")) continue;
      const auto pieces = state.get<Spume::label>("pieces");
      // By type, then by id: the order of a serial run's files.
      std::vector<Spume::label> order(p.size());
      std::iota(order.begin(), order.end(), 0);
      const auto& type = p.types();
      const auto& id = p.ids();
      std::stable_sort(order.begin(), order.end(), [&](Spume::label a, Spume::label b) {
        return type[a] != type[b] ? type[a] < type[b] : id[a] < id[b];
      });
      p.reorder(order);
      Spume::Dictionary kept(state);
      for (const char* k : {"pieces", "sets", "typeNames", "dimensions"}) kept.remove(k);
      Spume::writeTimeDirectory(caseDir, t.name, t.time, p, kept);
      std::cout << "Reconstructed " << t.name << "/: " << p.size() << " particles from " << pieces << " pieces\n";
      ++joined;
    }
    if (joined > 0) Spume::writePvdIndex(caseDir);
    std::cout << (joined ? "" : "No time directory in pieces\n");
    return 0;
  } catch (const std::exception& e) {
    return Spume::reportFatal(e, "spumeReconstruct");
  }
}
