#include "parallel/Decomposition.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iomanip>

#include "core/error.hpp"

namespace Spume {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Every field of a particle, in the fields' (name) order, which is the same
// on every rank: a particle travels as one row of bytes.
using Column = Decomposition::Column;

std::vector<Column> columns(ParticleSet& p) {
  std::vector<Column> c;
  for (auto& [name, field] : p.fields())
    std::visit(
        [&](auto& v) {
          using T = typename std::decay_t<decltype(v)>::value_type;
          c.push_back({reinterpret_cast<char*>(v.data()), sizeof(T)});
        },
        field);
  return c;
}

std::size_t rowBytes(const std::vector<Column>& c) {
  std::size_t n = 0;
  for (const auto& k : c) n += k.bytes;
  return n;
}

void pack(const std::vector<Column>& c, const std::vector<label>& rows, std::vector<char>& out) {
  const std::size_t row = rowBytes(c);
  out.resize(rows.size() * row);
  char* o = out.data();
  for (const label i : rows)
    for (const auto& k : c) {
      std::memcpy(o, k.data + static_cast<std::size_t>(i) * k.bytes, k.bytes);
      o += k.bytes;
    }
}

// The rows of `in` into particles first, first + 1, ...
void unpack(const std::vector<Column>& c, const std::vector<char>& in, std::size_t first) {
  const std::size_t row = rowBytes(c);
  const std::size_t n = row ? in.size() / row : 0;
  const char* o = in.data();
  for (std::size_t i = first; i < first + n; ++i)
    for (const auto& k : c) {
      std::memcpy(k.data + i * k.bytes, o, k.bytes);
      o += k.bytes;
    }
}

// A fingerprint of the field layout: the ranks must agree on it.
double layoutSignature(const ParticleSet& p) {
  std::uint64_t h = 1469598103934665603ull;
  for (const auto& [name, field] : p.fields()) {
    for (const char ch : name) h = (h ^ static_cast<unsigned char>(ch)) * 1099511628211ull;
    h = (h ^ field.index()) * 1099511628211ull;
  }
  return static_cast<double>(h >> 12);
}

}  // namespace

Decomposition::Decomposition(const Communicator& comm, int dimension, const Domain& domain)
    : comm_(comm), dimension_(dimension), domain_(domain), partitioner_(comm.partitioner(dimension)) {
  const char* check = std::getenv("SPUME_CHECK_DECOMPOSITION");
  check_ = check && *check && std::string(check) != "0";
  if (!partitioner_) throw FatalError("a parallel run needs the parallel plugin's partitioner (spumeRun -parallel)");
  const std::size_t n = static_cast<std::size_t>(comm_.size());
  sendList_.resize(n);
  recvCount_.assign(n, 0);
  send_.resize(n);
  recv_.resize(n);
}

Decomposition::~Decomposition() = default;

void Decomposition::setWidths(scalar interaction, scalar margin) {
  interaction_ = interaction;
  margin_ = margin;
  stale_ = true;
}

double Decomposition::imbalance(const ParticleSet& p) const {
  double w = 0;
  const auto& type = p.types();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto t = static_cast<std::size_t>(type[i]);
    w += t < typeWeights_.size() ? typeWeights_[t] : 1.0;
  }
  const double total = comm_.sum(w), largest = comm_.max(w);
  return total > 0 ? largest * comm_.size() / total : 1.0;
}

void Decomposition::partition(const ParticleSet& p) {
  std::vector<double> w(p.size(), 1.0);
  const auto& type = p.types();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto t = static_cast<std::size_t>(type[i]);
    if (t < typeWeights_.size()) w[i] = typeWeights_[t];
  }
  partitioner_->partition(p.positions(), w);
  ++repartitions_;
}

void Decomposition::distribute(ParticleSet& p) {
  const std::size_t ranks = static_cast<std::size_t>(comm_.size()), me = static_cast<std::size_t>(comm_.rank());
  std::vector<label> mine;
  mine.reserve(p.size() / ranks + 1);
  for (std::size_t i = me; i < p.size(); i += ranks) mine.push_back(static_cast<label>(i));
  total_ = static_cast<std::int64_t>(p.size());
  p.reorder(mine);
  ghosts_ = 0;
  partition(p);
  moveToOwners(p);
}

bool Decomposition::rebuildDue(const ParticleSet& p, scalar reserve) const {
  bool due = stale_ || p.size() != xBuilt_.size();
  if (!due) {
    const auto& x = p.positions();
    const Vec3 L = domain_.period();
    scalar d2 = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      Vec3 d = x[i] - xBuilt_[i];
      for (int k = 0; k < 3; ++k)
        if (L[k] > 0) d[k] -= L[k] * std::round(d[k] / L[k]);
      d2 = std::max(d2, d.squaredNorm());
    }
    due = std::sqrt(d2) > 0.5 * margin_ - reserve;
  }
  return comm_.any(due);
}

void Decomposition::migrate(ParticleSet& p) {
  if (ghosts_ > 0 && p.size() == owned_ + ghosts_)
    throw FatalError("Decomposition::migrate with the ghosts still in the particle set");
  const auto t0 = Clock::now();
  if (imbalance(p) > imbalanceTolerance_) partition(p);
  buildSeconds_ += since(t0);
  moveToOwners(p);
}

void Decomposition::moveToOwners(ParticleSet& p) {
  const auto t0 = Clock::now();
  const int me = comm_.rank();
  const std::size_t ranks = static_cast<std::size_t>(comm_.size());
  std::vector<std::vector<label>> leaving(ranks);
  std::vector<label> keep;
  keep.reserve(p.size());
  const auto& x = p.positions();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int r = partitioner_->owner(x[i]);
    if (r == me)
      keep.push_back(static_cast<label>(i));
    else
      leaving[static_cast<std::size_t>(r)].push_back(static_cast<label>(i));
  }
  {
    const auto c = columns(p);
    for (std::size_t r = 0; r < ranks; ++r) pack(c, leaving[r], send_[r]);
  }
  comm_.exchange(send_, recv_);
  migrated_ += static_cast<long>(p.size() - keep.size());
  p.reorder(keep);
  const std::size_t kept = p.size();
  std::size_t arriving = 0;
  {
    const auto c = columns(p);
    const std::size_t row = rowBytes(c);
    for (std::size_t r = 0; r < ranks; ++r) arriving += row ? recv_[r].size() / row : 0;
  }
  p.resize(kept + arriving);
  const auto c = columns(p);
  const std::size_t row = rowBytes(c);
  std::size_t at = kept;
  for (std::size_t r = 0; r < ranks; ++r) {
    unpack(c, recv_[r], at);
    at += row ? recv_[r].size() / row : 0;
  }
  owned_ = p.size();
  ghosts_ = 0;
  stale_ = true;
  buildSeconds_ += since(t0);
}

void Decomposition::buildHalo(const ParticleSet& p) {
  const auto t0 = Clock::now();
  const double signature = layoutSignature(p);
  if (comm_.min(signature) != comm_.max(signature))
    throw AgreedError(
        "parallel run: the ranks' particles hold different fields (a model that adds a field on "
        "some ranks only)");
  const int me = comm_.rank();
  const std::size_t ranks = static_cast<std::size_t>(comm_.size());
  for (auto& s : sendList_) s.clear();
  owned_ = p.size();
  const scalar w = interaction_ + margin_;
  const auto& x = p.positions();
  const Vec3 L = domain_.period();
  std::vector<int> to;
  for (std::size_t i = 0; i < x.size(); ++i) {
    to.clear();
    Vec3 lo = x[i].array() - w, hi = x[i].array() + w;
    if (dimension_ == 2) lo.z() = hi.z() = x[i].z();
    // The box, and its images across the periodic faces it reaches.
    int shifts[3][2] = {{0, 0}, {0, 0}, {0, 0}};
    int count[3] = {1, 1, 1};
    for (int k = 0; k < dimension_; ++k) {
      if (!(L[k] > 0)) continue;
      if (lo[k] < domain_.min[k]) shifts[k][count[k]++] = 1;
      if (hi[k] > domain_.max[k]) shifts[k][count[k]++] = -1;
    }
    for (int a = 0; a < count[0]; ++a)
      for (int b = 0; b < count[1]; ++b)
        for (int c = 0; c < count[2]; ++c) {
          const Vec3 s(shifts[0][a] * L[0], shifts[1][b] * L[1], shifts[2][c] * L[2]);
          partitioner_->ranksTouching(lo + s, hi + s, to);
        }
    std::sort(to.begin(), to.end());
    to.erase(std::unique(to.begin(), to.end()), to.end());
    for (const int r : to)
      if (r != me) sendList_[static_cast<std::size_t>(r)].push_back(static_cast<label>(i));
  }
  // Each rank learns how many ghosts the others send it.
  for (std::size_t r = 0; r < ranks; ++r) {
    const std::uint64_t n = sendList_[r].size();
    send_[r].resize(sizeof n);
    std::memcpy(send_[r].data(), &n, sizeof n);
  }
  comm_.exchange(send_, recv_);
  ghosts_ = 0;
  for (std::size_t r = 0; r < ranks; ++r) {
    std::uint64_t n = 0;
    if (recv_[r].size() == sizeof n) std::memcpy(&n, recv_[r].data(), sizeof n);
    recvCount_[r] = static_cast<std::size_t>(n);
    ghosts_ += recvCount_[r];
  }
  xBuilt_ = x;
  stale_ = false;
  ++builds_;
  ghostSum_ += static_cast<double>(ghosts_);
  buildSeconds_ += since(t0);
}

void Decomposition::checkOwnership(const ParticleSet& p) {
  const std::vector<globalId> ids = comm_.allGather(p.ids());
  std::vector<globalId> sorted = ids;
  std::sort(sorted.begin(), sorted.end());
  std::string problem;
  // (A rank that removed or added particles asks all to count afresh.)
  if (comm_.any(total_ < 0)) total_ = static_cast<std::int64_t>(sorted.size());
  if (sorted.size() != static_cast<std::size_t>(total_))
    problem =
        std::to_string(sorted.size()) + " particles owned over the ranks, " + std::to_string(total_) + " distributed";
  for (std::size_t k = 1; k < sorted.size() && problem.empty(); ++k)
    if (sorted[k] == sorted[k - 1]) problem = "particle " + std::to_string(sorted[k]) + " is owned twice";
  if (!problem.empty()) throw AgreedError("decomposition check (SPUME_CHECK_DECOMPOSITION): " + problem);
}

void Decomposition::appendGhosts(ParticleSet& p) {
  if (check_) checkOwnership(p);
  if (p.size() != owned_)
    throw FatalError("Decomposition::appendGhosts: " + std::to_string(p.size()) +
                     " particles, the halo was built for " + std::to_string(owned_));
  p.resize(owned_ + ghosts_);
  refreshGhosts(p);
}

void Decomposition::refreshGhosts(ParticleSet& p) { refreshColumns(columns(p), p.size()); }

void Decomposition::refreshArray(char* data, std::size_t size, std::size_t bytes) {
  refreshColumns({{data, bytes}}, size);
}

// Each rank's send list packed column by column into rows, exchanged, and
// the rows received written into the ghosts, rank after rank.
void Decomposition::refreshColumns(const std::vector<Column>& c, std::size_t size) {
  const auto t0 = Clock::now();
  if (size != owned_ + ghosts_)
    throw FatalError("Decomposition: ghosts refreshed in " + std::to_string(size) + " particles, expected " +
                     std::to_string(owned_ + ghosts_));
  const std::size_t ranks = static_cast<std::size_t>(comm_.size());
  const std::size_t row = rowBytes(c);
  for (std::size_t r = 0; r < ranks; ++r) {
    pack(c, sendList_[r], send_[r]);
    refreshBytes_ += static_cast<double>(send_[r].size());
  }
  comm_.exchange(send_, recv_);
  std::size_t at = owned_;
  for (std::size_t r = 0; r < ranks; ++r) {
    if (recv_[r].size() != recvCount_[r] * row)
      throw FatalError("Decomposition: rank " + std::to_string(r) + " sent " + std::to_string(recv_[r].size()) +
                       " bytes of ghosts, expected " + std::to_string(recvCount_[r] * row));
    unpack(c, recv_[r], at);
    at += recvCount_[r];
  }
  ++refreshes_;
  refreshSeconds_ += since(t0);
}

void Decomposition::removeGhosts(ParticleSet& p) const {
  if (p.size() == owned_ + ghosts_) p.resize(owned_);
}

void Decomposition::report(std::ostream& os, double runSeconds) const {
  const double ghosts = comm_.sum(static_cast<double>(builds_ ? ghostSum_ / builds_ : 0));
  const double owned = comm_.sum(static_cast<double>(owned_));
  const double build = comm_.max(buildSeconds_), refresh = comm_.max(refreshSeconds_);
  const double bytes = comm_.sum(refreshBytes_);
  const double migrated = comm_.sum(static_cast<double>(migrated_));
  os << "Decomposition: " << comm_.size() << " ranks, " << partitioner_->description() << "; " << builds_
     << " halo builds, " << repartitions_ << " partitions, " << migrated << " migrations, " << std::setprecision(3)
     << ghosts << " ghosts on average (" << (owned > 0 ? 100 * ghosts / owned : 0)
     << "% of the particles); halo exchange " << refresh << " s (" << (runSeconds > 0 ? 100 * refresh / runSeconds : 0)
     << "%, " << (refreshes_ ? bytes / refreshes_ / 1e6 : 0) << " MB each), builds and migration " << build << " s ("
     << (runSeconds > 0 ? 100 * build / runSeconds : 0) << "%), slowest rank\n"
     << std::setprecision(6);
}

}  // namespace Spume
