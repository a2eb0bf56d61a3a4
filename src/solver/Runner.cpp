#include "solver/Runner.hpp"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "dictionary/Keyword.hpp"
#include "io/TimeDirectory.hpp"
#include "parallel/Decomposition.hpp"
#include "registry/PluginLoader.hpp"
#include "solver/Progress.hpp"

namespace fs = std::filesystem;

namespace Spume {

namespace {
std::atomic<int> stopSignal{0};

// The state file's particle spacing (written by spumeGen and every write).
const auto particleSpacingKw = Keyword<scalar>::required("particleSpacing", "m", "l0", Range::positive());
const auto stateTimeKw =
    Keyword<scalar>::computed("time", "the directory's name", "s", "the state's time", Range::any());
const Keyword<globalId> stateTimeIndexKw{"timeIndex", 0, "-", "the state's step number", Range::nonNegative()};
const auto stateDeltaTKw =
    Keyword<scalar>::computed("deltaT", "controlDict's deltaT", "s", "the state's time step", Range::positive());
const Keyword<scalar> stateAdjustedDeltaTKw{
    "adjustedDeltaT", 0, "s", "the step before it was shortened to meet a write time", Range::nonNegative()};
const auto solverKw =
    Keyword<word>::required("solver", "-", "the solver: loads lib<solver>Solver.so (mps, explicitMps, wcsph)");
const Keyword<std::vector<word>> libsKw{"libs", {}, "-", "further plugin libraries to load, (\"libX.so\" ...)"};
const auto minDeltaTKw = Keyword<scalar>::computed(
    "minDeltaT", "1e-6 deltaT", "s", "stop as diverging when the stable step falls below this", Range::positive());
// A stable step ten thousand times below the largest the run has taken means
// speeds ten thousand times those it has had (Courant) or far beyond the
// sound speed (acoustic limit): no flow does that, a diverging one does it in
// a few steps, and below an absolute minDeltaT it would crawl on for minutes.
const Keyword<scalar> minDeltaTRatioKw{"minDeltaTRatio", 1e-4, "-",
                                       "stop as diverging when the stable step falls below this times the largest "
                                       "step of the run",
                                       Range::above(0, 1)};
const Keyword<label> checkIntervalKw{"checkInterval", 10, "steps",
                                     "check the state for NaN (and keep it as the last good one) this often",
                                     Range::atLeast(1)};
const Keyword<word> writeCompressionKw{"writeCompression",
                                       "none",
                                       "none | lz4 | zlib for the VTK files (off: none, on: zlib)",
                                       {"none", "lz4", "zlib", "off", "on"}};

std::string exact(double v) {
  std::ostringstream os;
  os << std::setprecision(17) << v;
  return os.str();
}
}  // namespace

void Runner::requestStop(int signal) { stopSignal = signal; }

std::vector<KeywordInfo> Runner::keywords() {
  std::vector<KeywordInfo> k = {solverKw.info(), libsKw.info()};
  for (const auto& from : {Case::keywords(), Time::keywords()}) k.insert(k.end(), from.begin(), from.end());
  k.insert(k.end(), {minDeltaTKw.info(), minDeltaTRatioKw.info(), checkIntervalKw.info(), writeCompressionKw.info()});
  for (const auto& i : Domain::keywords()) k.push_back(i);
  k.push_back(
      {"functions", "none", "-", "name { type probes|surgeFront|...; ... } (spumeInfo -family functionObject)", ""});
  return k;
}

Runner::Runner(const fs::path& caseDir) : case_(caseDir), lock_(case_.path(), "spumeRun") {
  const Dictionary& cd = case_.controlDict();
  const word c = writeCompressionKw.read(cd);
  compression_ = c == "lz4"                   ? VtkCompression::lz4
                 : (c == "zlib" || c == "on") ? VtkCompression::zlib
                                              : VtkCompression::none;
  minDeltaT_ = minDeltaTKw.read(cd, 1e-6 * case_.time().deltaT());
  minDeltaTRatio_ = minDeltaTRatioKw.read(cd);
  checkInterval_ = checkIntervalKw.read(cd);
  loadLibraries();
  solver_ = ParticleSolver::Table::New(case_.controlDict(), "solver", case_);
  case_.setSolver(solver_.get());
  readInitialState();
  checkForeignDirectories();
  if (const Communicator& comm = Communicator::world(); comm.parallel()) {
    if (!solver_->runsInParallel())
      throw AgreedError("solver " + solverKw.read(cd) +
                        " does not run in parallel (spumeRun -parallel): run it without -parallel");
    decomposition_ = std::make_unique<Decomposition>(comm, case_.dimension(), case_.domain());
    decomposition_->distribute(case_.particles());
    case_.setDecomposition(decomposition_.get());
  }
  boundaries_ = BoundaryCondition::list(case_);
  for (const auto& b : boundaries_)
    if (decomposition_ && !b->runsInParallel())
      throw AgreedError("constant/boundaries: boundary '" + b->name() +
                        "' does not run in parallel (spumeRun -parallel): run the case without -parallel");
  for (auto& b : boundaries_) b->initialise(case_.particles());
  if (decomposition_ && !boundaries_.empty()) decomposition_->invalidate();  // an inflow's new buffer
  solver_->initialise();
  if (const Dictionary* fns = case_.controlDict().findDict("functions")) {
    for (const auto& e : fns->entries()) {
      if (!e->isDict()) continue;
      e->markUsed();
      const Dictionary& d = e->dict();
      functions_.push_back(FunctionObject::Table::New(d, "type", e->keyword(), d, case_));
    }
  }
}

Runner::~Runner() = default;

void Runner::loadLibraries() {
  const Dictionary& cd = case_.controlDict();
  if (const Entry* libs = cd.findEntry("libs")) {
    for (const auto& lib : Dictionary::convert<std::vector<word>>(*libs))
      PluginLoader::global().load(lib, libs->file(), libs->line());
    libsKw.readEntry(*libs);
  }
}

void Runner::readInitialState() {
  Time& time = case_.time();
  fs::path dir;
  if (time.startFromLatest()) {
    auto dirs = listTimeDirectories(case_.path());
    if (dirs.empty())
      throw FatalError("startFrom latestTime: no complete time directory in " + case_.path().string() +
                       " (run spumeGen first)");
    dir = case_.path() / dirs.back().name;
  } else {
    dir = case_.path() / Time::timeName(time.startTime());
    if (!fs::is_directory(dir)) throw FatalError("no initial time directory " + dir.string() + " (run spumeGen first)");
  }
  Dictionary state;
  case_.particles() = readTimeDirectory(dir, &state);
  if (case_.particles().dimension() != case_.dimension())
    throw FatalError(dir.string() + " holds " + std::to_string(case_.particles().dimension()) +
                     "D particles but controlDict says dimensions " + std::to_string(case_.dimension()));
  // The state is checked against the directory's name and particleDict:
  // a copied or renamed directory, or one of another resolution, would
  // otherwise be run as it says.
  const std::string name = dir.filename().string();
  scalar named = 0;
  timeFromName(name, named);  // the directory was found by its time, or as startTime's name
  lastGoodDirectory_ = name;
  const scalar stateTime = stateTimeKw.read(state, named);
  if (!(std::abs(named - stateTime) <= 1e-9 * std::max(std::abs(stateTime), time.deltaT())))
    throw FatalIOError("the state of time directory '" + name + "' says time " + detail::keywordText(stateTime) +
                           ": a directory named after another time (copied or renamed?)",
                       state.lookupEntry("time"));
  time.restart(stateTime, stateTimeIndexKw.read(state), stateDeltaTKw.read(state, time.deltaT()),
               stateAdjustedDeltaTKw.read(state));
  const scalar l0 = particleSpacingKw.read(state);
  if (const fs::path pdFile = case_.path() / "system" / "particleDict"; fs::is_regular_file(pdFile)) {
    // spumeGen's dictionary, read here for l0 alone (its other entries are
    // not this run's to report as unused).
    const Dictionary pd = Dictionary::fromFile(pdFile);
    if (const Entry* e = pd.findEntry("l0")) {
      const scalar l0Dict = Dictionary::convert<scalar>(*e);
      if (!(std::abs(l0Dict - l0) <= 1e-9 * l0))
        throw FatalIOError("the particles of " + name + "/ were made at l0 = " + detail::keywordText(l0) +
                               " (its state file), but system/particleDict gives l0 = " + detail::keywordText(l0Dict) +
                               ": run spumeGen -clean for the new resolution, or set l0 back",
                           *e);
    }
  }
  case_.setParticleSpacing(l0);
  if (const Dictionary* s = state.findDict("solver")) solver_->readState(*s);
  state.markAllUsed();
  case_.log() << "Starting from time " << Time::timeName(time.value()) << " (" << dir.filename().string() << "), "
              << case_.particles().size() << " particles\n";
}

// A directory with a time for a name that this run would write into, and
// that Spume did not write, stops the run before its first step rather than
// at the write that would have to replace it.
void Runner::checkForeignDirectories() const {
  std::string list;
  for (const auto& d : foreignTimeDirectories(case_.path()))
    if (d.time > case_.time().value() && d.time <= case_.time().endTime()) list += "\n    " + d.name + "/ " + d.why;
  if (list.empty()) return;
  throw FatalError("the case holds directories named as times of this run that Spume did not write:" + list +
                   "\n    Spume does not replace them (their files would be lost): move them out of " +
                   case_.path().string());
}

void Runner::write() {
  const Time& time = case_.time();
  Dictionary state;
  state.add("dimensions", std::to_string(case_.dimension()));
  state.add("time", exact(time.value()));
  state.add("timeIndex", std::to_string(time.timeIndex()));
  state.add("deltaT", exact(time.deltaT()));
  state.add("adjustedDeltaT", exact(time.adjustedDeltaT()));
  state.add("particleSpacing", exact(case_.particleSpacing()));
  solver_->writeState(state.addDict("solver"));
  const std::string name = time.timeName();
  writeTimeDirectory(case_.path(), name, time.value(), case_.particles(), state, solver_->writeFields(), compression_);
  if (Communicator::world().master()) writePvdIndex(case_.path());
  for (auto& f : functions_) f->write();
  if (written_.empty() || written_.back() != name) written_.push_back(name);
  purge();
  case_.log() << "Writing " << name << "/\n";
}

void Runner::purge() {
  const int keep = case_.time().purgeWrite();
  if (keep <= 0) return;
  if (!Communicator::world().master()) {
    // The first rank removes the directories; the names are the same.
    while (written_.size() > static_cast<std::size_t>(keep)) written_.erase(written_.begin());
    return;
  }
  bool removed = false;
  while (written_.size() > static_cast<std::size_t>(keep)) {
    removeTimeDirectory(case_.path(), written_.front());
    written_.erase(written_.begin());
    removed = true;
  }
  if (removed) writePvdIndex(case_.path());
}

// Wraps the particles along the periodic directions, then checks the others.
void Runner::applyDomain() {
  const Domain& D = case_.domain();
  ParticleSet& p = case_.particles();
  auto& x = p.positions();
  const int dim = case_.dimension();
  if (D.anyPeriodic()) {
    const std::size_t n = p.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) x[i] = D.wrapped(x[i]);
  }
  std::vector<label> keep;
  keep.reserve(p.size());
  std::string outside;
  for (std::size_t i = 0; i < p.size(); ++i) {
    bool inside = true;
    for (int d = 0; d < dim; ++d) inside = inside && (D.periodic[d] || (x[i][d] >= D.min[d] && x[i][d] <= D.max[d]));
    if (inside) {
      keep.push_back(static_cast<label>(i));
      continue;
    }
    if (!D.removeOutside && outside.empty()) {
      std::ostringstream msg;
      msg << "particle " << p.ids()[i] << " (" << p.typeNames()[p.types()[i]] << ") at (" << x[i].x() << ' ' << x[i].y()
          << ' ' << x[i].z() << ") left the domain box (" << D.min.transpose() << ") (" << D.max.transpose()
          << ") at step " << case_.time().timeIndex()
          << " (set domain { outside remove; } in system/controlDict to remove such particles)";
      outside = msg.str();
    }
  }
  const Communicator& comm = Communicator::world();
  comm.throwFirst(outside);
  const std::int64_t removed = comm.sum(static_cast<std::int64_t>(p.size() - keep.size()));
  if (removed == 0) return;
  case_.log() << "Removed " << removed << " particles that left the domain\n";
  if (keep.size() == p.size()) return;
  p.reorder(keep);
  solver_->renumbered(keep);
}

// The boundaries in turn; the solver hears of every change at once, with
// the composed renumbering (-1 for a particle a boundary added), or that
// walls moved.
void Runner::applyBoundaries() {
  if (boundaries_.empty()) return;
  ParticleSet& p = case_.particles();
  std::vector<label> perm(p.size());
  for (std::size_t i = 0; i < perm.size(); ++i) perm[i] = static_cast<label>(i);
  bool changed = false, moved = false;
  for (auto& b : boundaries_) {
    BoundaryCondition::Change c = b->apply(p);
    moved = moved || c.moved;
    if (!c.changed) continue;
    changed = true;
    if (!c.perm.empty()) {
      std::vector<label> next(c.perm.size());
      for (std::size_t i = 0; i < c.perm.size(); ++i) next[i] = perm[static_cast<std::size_t>(c.perm[i])];
      perm = std::move(next);
    }
    perm.resize(p.size(), -1);
  }
  if (moved) solver_->particlesMoved();
  if (changed) solver_->renumbered(perm);
}

void Runner::checkState() const {
  const ParticleSet& p = case_.particles();
  const auto bad = p.firstNonFinite();
  const Communicator& comm = Communicator::world();
  if (comm.parallel()) {
    std::string mine;
    if (bad) {
      const Vec3& x = p.positions()[bad->index];
      std::ostringstream msg;
      msg << "the solution diverged at step " << case_.time().timeIndex() << ", time " << case_.time().value()
          << ": field '" << bad->field << "' of particle " << p.ids()[bad->index] << " ("
          << p.typeNames()[p.types()[bad->index]] << ", at (" << x.x() << ' ' << x.y() << ' ' << x.z() << "), rank "
          << comm.rank() << ") is not finite";
      mine = msg.str();
    }
    comm.throwFirst(mine);
    return;
  }
  if (!bad) return;
  const Vec3& x = p.positions()[bad->index];
  std::ostringstream msg;
  msg << "the solution diverged at step " << case_.time().timeIndex() << ", time " << case_.time().value()
      << ": field '" << bad->field << "' of particle " << p.ids()[bad->index] << " ("
      << p.typeNames()[p.types()[bad->index]] << ", at (" << x.x() << ' ' << x.y() << ' ' << x.z()
      << ")) is not finite";
  throw FatalError(msg.str());
}

RunSummary Runner::run(std::int64_t maxSteps) {
  Time& time = case_.time();
  RunSummary summary;
  Progress progress(time.value(), time.endTime());
  auto& log = case_.log();
  const Communicator& comm = Communicator::world();
  if (comm.parallel())
    log << "Ranks: " << comm.size() << " x " << omp_get_max_threads() << " threads (" << comm.description()
        << "; OpenMP)\n\nStarting time loop\n\n";
  else
    log << "Threads: " << omp_get_max_threads() << " (OpenMP)\n\nStarting time loop\n\n";
  const auto t0 = std::chrono::steady_clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  // Function objects see the initial state too (a fresh start only: a
  // restart would repeat the row of its start time).
  if (time.timeIndex() == 0)
    for (auto& f : functions_) f->execute();
  lastGood_.copyFrom(case_.particles());
  lastGoodTime_ = time.value();
  lastGoodIndex_ = time.timeIndex();
  // The last checked state, written unless it is on disk already (the start
  // directory, whatever its name, or a write time): an error on the first
  // step leaves 0/ as spumeGen wrote it. A failure of that write (a full
  // disk) is logged, and the error that stopped the run is the one reported.
  auto restoreLastGood = [&] {
    case_.particles() = lastGood_;
    time.restart(lastGoodTime_, lastGoodIndex_, time.deltaT(), time.adjustedDeltaT());
    if (!lastGoodDirectory_.empty() && fs::is_regular_file(case_.path() / lastGoodDirectory_ / "state")) {
      log << "The last good state is " << lastGoodDirectory_ << "/, written already\n";
      return;
    }
    log << "Writing the last good state\n";
    try {
      write();
    } catch (const std::exception& e) {
      log << "The last good state could not be written: " << e.what() << "\n";
    }
  };
  // After an error: the last good state written, when every rank has the
  // error (an AgreedError) or the run is serial. An error of one rank of a
  // parallel run is not: the others may be waiting in a collective, so it
  // goes straight to spumeRun, which stops every rank.
  auto recover = [&](const FatalError& e) {
    if (!comm.parallel() || dynamic_cast<const AgreedError*>(&e)) restoreLastGood();
  };
  // The present state, which may be an unchecked one (checkInterval): the
  // last good one instead if it is not finite.
  auto writeChecked = [&] {
    try {
      checkState();
    } catch (const FatalError& e) {
      recover(e);
      throw;
    }
    write();
  };
  // Every model has read its keywords by now: a misspelt one is reported
  // before the first step, even if the run then stops on an error.
  case_.reportUnused();
  while (time.running()) {
    // A signal reaches the ranks at different moments: they stop together
    // at the first step that one of them has seen it by.
    const int signal =
        comm.parallel() ? static_cast<int>(comm.max(static_cast<double>(stopSignal.load()))) : stopSignal.load();
    if (signal) {
      log << "\nSignal " << signal << " received: writing the current state and stopping\n";
      writeChecked();
      summary.interrupted = true;
      summary.signal = signal;
      break;
    }
    const scalar stable = comm.min(solver_->stableDeltaT());
    const scalar floor = std::max(minDeltaT_, minDeltaTRatio_ * largestDeltaT_);
    if (time.adjustTimeStep() && !(stable >= floor)) {
      // A collapsing stable step means the velocities are blowing up; a NaN
      // one, that a field is no longer finite, which checkState names. The
      // present state may be neither checked nor finite: the last checked
      // one is written, as for an error inside the step.
      std::ostringstream msg;
      msg << "the solution is diverging at step " << time.timeIndex() << ", time " << time.value()
          << ": the stable time step fell to " << stable << " s, below ";
      if (floor > minDeltaT_)
        msg << "minDeltaTRatio " << minDeltaTRatio_ << " times the run's largest step " << largestDeltaT_ << " s";
      else
        msg << "minDeltaT = " << minDeltaT_ << " s";
      msg << " (Courant number " << comm.max(solver_->courantNumber()) << ")";
      try {
        checkState();
        if (comm.parallel()) throw AgreedError(msg.str());
        throw FatalError(msg.str());
      } catch (const FatalError& e) {
        recover(e);
        throw;
      }
    }
    time.adjustDeltaT(stable);
    time.advance();
    largestDeltaT_ = std::max(largestDeltaT_, time.deltaT());
    progress.clear();
    log << "Time = " << time.timeName() << "\n";
    const bool checked = time.writeTime() || time.timeIndex() % checkInterval_ == 0;
    try {
      solver_->checkDeltaT();
      solver_->preSolve();
      solver_->updateNeighbours();
      solver_->explicitStep();
      solver_->pressureStep();
      solver_->correct();
      solver_->postSolve();
      applyBoundaries();
      if (case_.domain().defined) applyDomain();
      // A fixed step is checked on the state it reached too (the adaptive
      // step was chosen from the limit); the last step is no exception.
      if (!time.adjustTimeStep()) solver_->checkDeltaT();
      // Every checkInterval steps and before every write: a NaN is never
      // written, and the snapshot below is always a checked state.
      if (checked) checkState();
    } catch (const FatalError& e) {
      recover(e);
      throw;
    }
    for (auto& f : functions_) f->execute();
    ++summary.steps;
    summary.interactions += static_cast<double>(solver_->interactions());
    log << "deltaT = " << time.deltaT() << "  Courant Number max: " << comm.max(solver_->courantNumber()) << "\n";
    if (time.writeTime()) write();
    log << "ExecutionTime = " << std::fixed << std::setprecision(2) << seconds() << " s\n\n" << std::defaultfloat;
    if (checked) {
      lastGoodDirectory_ = time.writeTime() ? time.timeName() : std::string();
      lastGood_.copyFrom(case_.particles());
      lastGoodTime_ = time.value();
      lastGoodIndex_ = time.timeIndex();
    }
    progress.update(time.value(), seconds());
    if (maxSteps > 0 && summary.steps >= maxSteps && time.running()) {
      log << "\nStopping after " << summary.steps << " steps (-steps)\n";
      if (!time.writeTime()) writeChecked();
      break;
    }
  }
  progress.clear();
  for (auto& f : functions_) f->end();
  summary.wallSeconds = seconds();
  summary.interactions = comm.sum(summary.interactions);
  case_.reportUnused();
  log << "End\n\n"
      << "Steps: " << summary.steps << "\nWall time: " << summary.wallSeconds << " s\n";
  if (summary.steps > 0) {
    log << "Time per step: " << summary.wallSeconds / summary.steps * 1e3 << " ms\n";
    log << "Particle interactions: " << std::setprecision(15) << summary.interactions << std::setprecision(6) << "\n";
    if (summary.wallSeconds > 0)
      log << "Particle interactions per second: " << summary.interactions / summary.wallSeconds << "\n";
  }
  solver_->report(log);
  if (decomposition_) decomposition_->report(log, summary.wallSeconds);
  return summary;
}

}  // namespace Spume
