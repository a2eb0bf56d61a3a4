// spumeRun: runs the case in the current directory (or -case DIR) with the
// solver its system/controlDict names.
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <iostream>

#include "core/buildConfig.hpp"
#include "core/error.hpp"
#include "parallel/Communicator.hpp"
#include "solver/Runner.hpp"

static void usage() {
  std::cout << "Usage: spumeRun [-case DIR] [-steps N] [-parallel] [-help]\n"
               "  Runs the case (default: the current directory): loads the solver named by\n"
               "  system/controlDict, starts from its startTime or latestTime directory and\n"
               "  writes VTK time directories and <case>.pvd. Threads: OMP_NUM_THREADS.\n"
               "  -steps N  stops after N steps, writing the state reached (a trial run).\n"
               "  -parallel runs on the MPI ranks it was started on (mpirun -np N spumeRun\n"
               "            -parallel), the case decomposed into one region per rank;\n"
               "            each time directory holds a piece per rank and a .pvtp per set.\n"
               "  SIGINT, SIGTERM (and SIGUSR1, which mpirun forwards to the ranks) write the\n"
               "  present state and stop the run.\n";
}

int main(int argc, char** argv) {
  std::string caseDir = ".";
  long long maxSteps = 0;
  bool parallel = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "-parallel")) parallel = true;
  }
  if (parallel) {
    try {
      Spume::Communicator::useParallel(&argc, &argv);
    } catch (const std::exception& e) {
      return Spume::reportFatal(e, "spumeRun");
    }
  }
  const Spume::Communicator& comm = Spume::Communicator::world();
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "-parallel")) continue;
    if (!std::strcmp(argv[i], "-case")) {
      if (i + 1 >= argc) {
        std::cerr << "spumeRun: -case needs a case directory\n";
        return 1;
      }
      caseDir = argv[++i];
    } else if (!std::strcmp(argv[i], "-steps")) {
      char* end = nullptr;
      if (i + 1 < argc) maxSteps = std::strtoll(argv[i + 1], &end, 10);
      if (i + 1 >= argc || *end != '\0' || maxSteps < 1) {
        std::cerr << "spumeRun: -steps needs a whole number of steps, at least 1\n";
        return 1;
      }
      ++i;
    } else if (!std::strcmp(argv[i], "-help") || !std::strcmp(argv[i], "--help")) {
      usage();
      return 0;
    } else {
      std::cerr << "spumeRun: unknown argument '" << argv[i] << "'\n";
      usage();
      return 1;
    }
  }
  if (comm.master()) std::cout << "spumeRun (Spume " << SPUME_VERSION << ")\nCase: " << caseDir << "\n\n";
  std::signal(SIGINT, Spume::Runner::requestStop);
  std::signal(SIGTERM, Spume::Runner::requestStop);
  // mpirun forwards SIGUSR1 to every rank (SIGINT and SIGTERM it answers by
  // killing them): `kill -USR1 <mpirun's pid>` stops a parallel run cleanly.
  std::signal(SIGUSR1, Spume::Runner::requestStop);
  int code = 0;
  try {
    Spume::Runner runner(caseDir);
    auto summary = runner.run(maxSteps);
    // 128 + the signal, as a shell reports a process the signal stopped.
    code = summary.interrupted ? 128 + summary.signal : 0;
  } catch (const Spume::AgreedError& e) {
    // Every rank has it: the first one says it.
    code = comm.master() ? Spume::reportFatal(e, "spumeRun") : 1;
  } catch (const std::exception& e) {
    if (!comm.parallel()) return Spume::reportFatal(e, "spumeRun");
    // One rank's error, which the others may be waiting on: it is said, and
    // every rank stops (the last complete time directory stays as it is).
    const std::string who =
        "spumeRun (rank " + std::to_string(comm.rank()) + " of " + std::to_string(comm.size()) + ")";
    Spume::reportFatal(e, who.c_str());
    comm.abort(1);
  }
  Spume::Communicator::finish();
  return code;
}
