#pragma once
// The ranks of a run and what they say to each other. A serial run has the
// one-rank communicator of the core (every operation a no-op or a copy); a
// run with `spumeRun -parallel` gets MPI's from the `parallel` plugin
// (libparallel.so, OpenMPI), loaded then and only then: a serial run never
// loads MPI.
//
// Every operation here is collective: each rank calls it, in the same order.
// A rank that stops on an error of its own while the others wait in a
// collective would hang the run, so an error that one rank finds (a
// divergence, a bad particle) is agreed on first (any, throwFirst)
// and thrown by every rank; one that cannot be agreed on aborts them all
// (abort), as spumeRun does for an error that escapes the time loop.
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "registry/RunTimeSelectionTable.hpp"

namespace Spume {

class Partitioner;

class Communicator {
 public:
  static constexpr const char* familyName = "communicator";
  static constexpr const char* pluginName = "parallel";  // libparallel.so
  // (argc, argv) of the program, for MPI_Init.
  using Table = RunTimeSelectionTable<Communicator, int*, char***>;

  virtual ~Communicator() = default;
  virtual int rank() const { return 0; }
  virtual int size() const { return 1; }
  bool master() const { return rank() == 0; }
  // True in a run started with -parallel (also on one rank): the output is
  // written in pieces, one per rank.
  virtual bool parallel() const { return false; }
  // "MPI 3.1, Open MPI v4.1.4" or "serial", for the log.
  virtual std::string description() const { return "serial"; }

  // In place, element by element over the ranks.
  virtual void sum(double*, std::size_t) const {}
  virtual void sum(std::int64_t*, std::size_t) const {}
  virtual void min(double*, std::size_t) const {}
  virtual void max(double*, std::size_t) const {}
  double sum(double v) const { return sum(&v, 1), v; }
  std::int64_t sum(std::int64_t v) const { return sum(&v, 1), v; }
  double min(double v) const { return min(&v, 1), v; }
  double max(double v) const { return max(&v, 1), v; }
  // True on every rank if it is true on some rank.
  bool any(bool v) const { return max(v ? 1.0 : 0.0) > 0; }
  virtual void barrier() const {}
  // root's text on every rank.
  virtual void broadcast(std::string&, int /*root*/ = 0) const {}
  // The message of the lowest rank that has one ("" if none has).
  virtual std::string firstMessage(const std::string& mine) const { return mine; }
  // When some rank has a message, every rank throws the lowest rank's: an
  // AgreedError in a parallel run, a FatalError in a serial one.
  void throwFirst(const std::string& mine) const;
  // Personalised exchange: send[r] goes to rank r, recv[r] comes from rank r
  // (both of size() entries; a rank's own entry is copied).
  virtual void exchange(const std::vector<std::vector<char>>& send, std::vector<std::vector<char>>& recv) const {
    recv = send;
  }
  // Every rank's values, concatenated in rank order, on every rank.
  template <class T>
  std::vector<T> allGather(const std::vector<T>& mine) const {
    if (size() == 1) return mine;
    const char* bytes = reinterpret_cast<const char*>(mine.data());
    std::vector<std::vector<char>> send(static_cast<std::size_t>(size()),
                                        std::vector<char>(bytes, bytes + mine.size() * sizeof(T))),
        recv;
    exchange(send, recv);
    std::vector<T> all;
    for (const auto& r : recv) {
      const std::size_t n = r.size() / sizeof(T), at = all.size();
      all.resize(at + n);
      std::memcpy(static_cast<void*>(all.data() + at), r.data(), n * sizeof(T));
    }
    return all;
  }
  // Stops every rank at once (MPI_Abort), for an error the ranks cannot
  // agree on. The serial communicator exits.
  [[noreturn]] virtual void abort(int code) const;
  // Spatial partitioning for a run of `dimension` (Zoltan's recursive
  // coordinate bisection); null for the serial communicator.
  virtual std::unique_ptr<Partitioner> partitioner(int /*dimension*/) const { return nullptr; }

  // The run's communicator: the serial one until useParallel.
  static Communicator& world();
  // Loads the parallel plugin and makes MPI's the run's communicator.
  static void useParallel(int* argc, char*** argv);
  // Finalises MPI when the program ends (spumeRun's last statement).
  static void finish();
};

// Where the particles go: a partition of space into one region per rank,
// kept between calls.
class Partitioner {
 public:
  virtual ~Partitioner() = default;
  // Collective: a new partition balancing the weights of the particles at x
  // (this rank's share of them).
  virtual void partition(const std::vector<Vec3>& x, const std::vector<double>& weight) = 0;
  // The rank whose region holds x (the last partition's).
  virtual int owner(const Vec3& x) const = 0;
  // Every rank whose region meets the box [lo, hi] (appended to out).
  virtual void ranksTouching(const Vec3& lo, const Vec3& hi, std::vector<int>& out) const = 0;
  virtual std::string description() const = 0;
};

}  // namespace Spume
