// The communicator of `spumeRun -parallel`: MPI_COMM_WORLD. MPI is started
// here with MPI_THREAD_FUNNELED (OpenMP threads inside a rank, MPI calls from
// the master thread only) and finalised when the communicator goes.
#include <mpi.h>

#include <cstring>

#include "ZoltanPartitioner.hpp"
#include "core/error.hpp"
#include "registry/PluginLoader.hpp"

namespace Spume {

class MpiCommunicator final : public Communicator {
 public:
  MpiCommunicator(int* argc, char*** argv) {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) {
      int provided = 0;
      MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
      owns_ = true;
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    // Errors are codes, checked here: a failed call is a FatalError, agreed
    // on or aborted by the caller.
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  }
  ~MpiCommunicator() override {
    int finalised = 0;
    MPI_Finalized(&finalised);
    if (owns_ && !finalised) MPI_Finalize();
  }

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  bool parallel() const override { return true; }
  std::string description() const override {
    char library[MPI_MAX_LIBRARY_VERSION_STRING];
    int length = 0;
    MPI_Get_library_version(library, &length);
    std::string text(library, static_cast<std::size_t>(length));
    if (const auto cut = text.find_first_of(",\n"); cut != std::string::npos) text.resize(cut);
    int major = 0, minor = 0;
    MPI_Get_version(&major, &minor);
    return "MPI " + std::to_string(major) + "." + std::to_string(minor) + ", " + text;
  }

  void sum(double* v, std::size_t n) const override { reduce(v, n, MPI_DOUBLE, MPI_SUM); }
  void sum(std::int64_t* v, std::size_t n) const override { reduce(v, n, MPI_INT64_T, MPI_SUM); }
  void min(double* v, std::size_t n) const override { reduce(v, n, MPI_DOUBLE, MPI_MIN); }
  void max(double* v, std::size_t n) const override { reduce(v, n, MPI_DOUBLE, MPI_MAX); }
  void barrier() const override { check(MPI_Barrier(MPI_COMM_WORLD), "MPI_Barrier"); }

  void broadcast(std::string& s, int root) const override {
    long long n = static_cast<long long>(s.size());
    check(MPI_Bcast(&n, 1, MPI_LONG_LONG, root, MPI_COMM_WORLD), "MPI_Bcast");
    s.resize(static_cast<std::size_t>(n));
    if (n > 0) check(MPI_Bcast(s.data(), static_cast<int>(n), MPI_CHAR, root, MPI_COMM_WORLD), "MPI_Bcast");
  }

  std::string firstMessage(const std::string& mine) const override {
    // The lowest rank with a message, then its message from there.
    double from = mine.empty() ? static_cast<double>(size_) : rank_;
    min(&from, 1);
    if (from >= size_) return {};
    std::string text = mine;
    broadcast(text, static_cast<int>(from));
    return text;
  }

  void exchange(const std::vector<std::vector<char>>& send, std::vector<std::vector<char>>& recv) const override {
    const std::size_t n = static_cast<std::size_t>(size_);
    std::vector<long long> sendCount(n), recvCount(n);
    for (std::size_t r = 0; r < n; ++r) sendCount[r] = static_cast<long long>(send[r].size());
    check(MPI_Alltoall(sendCount.data(), 1, MPI_LONG_LONG, recvCount.data(), 1, MPI_LONG_LONG, MPI_COMM_WORLD),
          "MPI_Alltoall");
    recv.resize(n);
    // Point to point (no displacement arrays of int: a halo may pass 2 GB).
    std::vector<MPI_Request> requests;
    requests.reserve(2 * n);
    for (std::size_t r = 0; r < n; ++r) {
      recv[r].resize(static_cast<std::size_t>(recvCount[r]));
      if (recvCount[r] == 0) continue;
      requests.emplace_back();
      check(MPI_Irecv(recv[r].data(), static_cast<int>(recvCount[r]), MPI_BYTE, static_cast<int>(r), tag_,
                      MPI_COMM_WORLD, &requests.back()),
            "MPI_Irecv");
    }
    for (std::size_t r = 0; r < n; ++r) {
      if (sendCount[r] == 0) continue;
      if (sendCount[r] > std::numeric_limits<int>::max())
        throw FatalError("MPI: a message of more than 2 GB to rank " + std::to_string(r));
      requests.emplace_back();
      check(MPI_Isend(send[r].data(), static_cast<int>(sendCount[r]), MPI_BYTE, static_cast<int>(r), tag_,
                      MPI_COMM_WORLD, &requests.back()),
            "MPI_Isend");
    }
    check(MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE), "MPI_Waitall");
  }

  [[noreturn]] void abort(int code) const override {
    std::cout.flush();
    std::cerr.flush();
    MPI_Abort(MPI_COMM_WORLD, code);
    std::_Exit(code);
  }

  std::unique_ptr<Partitioner> partitioner(int dimension) const override {
    return std::make_unique<ZoltanPartitioner>(MPI_COMM_WORLD, dimension);
  }

 private:
  template <class T>
  void reduce(T* v, std::size_t n, MPI_Datatype type, MPI_Op op) const {
    if (n == 0) return;
    check(MPI_Allreduce(MPI_IN_PLACE, v, static_cast<int>(n), type, op, MPI_COMM_WORLD), "MPI_Allreduce");
  }
  static void check(int code, const char* what) {
    if (code == MPI_SUCCESS) return;
    char text[MPI_MAX_ERROR_STRING];
    int length = 0;
    MPI_Error_string(code, text, &length);
    throw FatalError(std::string(what) + " failed: " + std::string(text, static_cast<std::size_t>(length)));
  }
  int rank_ = 0, size_ = 1;
  bool owns_ = false;
  static constexpr int tag_ = 7301;
};

SPUME_REGISTER(Communicator, MpiCommunicator, "mpi", "MPI_COMM_WORLD (OpenMPI), with Zoltan's RCB partitioner")

}  // namespace Spume

SPUME_PLUGIN()
