#include "Probes.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "SensorSupport.hpp"
#include "core/selectIndices.hpp"
#include "dictionary/Keyword.hpp"
#include "parallel/Communicator.hpp"

namespace Spume {

using sensors::vectorText;

namespace {

constexpr scalar nan = std::numeric_limits<scalar>::quiet_NaN();

const auto locationsKw = Keyword<std::vector<Vec3>>::required("probeLocations", "m", "points to sample ((x y z) ...)");
const Keyword<std::vector<word>> fieldsKw{
    "fields", {"p", "U"}, "-", "scalar or vector particle fields to sample, one file each"};
const Keyword<scalar> radiusKw{"radius", 2.1, "l0", "radius of the Shepard kernel average", Range::positive()};
const Keyword<std::vector<word>> typesKw{
    "particleTypes", {"fluid", "wall"}, "-", "particle types averaged (not dummy: no solved pressure)"};
const Keyword<label> writeEveryKw{"writeEvery", 1, "steps", "write a row every this many time steps",
                                  Range::atLeast(1)};

[[noreturn]] void badEntry(const Dictionary& dict, const std::string& key, const std::string& message) {
  if (const Entry* e = key.empty() ? nullptr : dict.findEntry(key)) throw FatalIOError("probes: " + message, *e);
  throw FatalIOError("probes: " + message, dict);
}

// "nan" spelt the same on every platform (never "-nan").
void writeValue(std::ostream& os, scalar v) {
  if (std::isnan(v))
    os << "nan";
  else
    os << v;
}

}  // namespace

Probes::Probes(const std::string& name, const Dictionary& dict, Case& c)
    : FunctionObject(name, dict, c),
      locations_(locationsKw.read(dict)),
      particleTypes_(typesKw.read(dict)),
      radius_(radiusKw.read(dict)),
      writeEvery_(writeEveryKw.read(dict)) {
  if (locations_.empty()) badEntry(dict, "probeLocations", "probeLocations holds no point");
  if (!(c.particleSpacing() > 0))
    badEntry(dict, "", "the particle spacing l0 is unknown (not in the initial state), so the radius is too");
  radius_ *= c.particleSpacing();

  const ParticleSet& p = c.particles();
  // The default types may be absent (a case without walls); a type the user
  // names must exist, or a misspelling would sample nothing.
  if (dict.found("particleTypes")) {
    for (const auto& t : particleTypes_) {
      if (p.findType(t) >= 0) continue;
      std::string msg = "unknown particle type '" + t + "'; the case has:";
      for (const auto& n : p.typeNames()) msg += " " + n;
      badEntry(dict, "particleTypes", msg);
    }
  }

  const auto fields = fieldsKw.read(dict);
  if (fields.empty()) badEntry(dict, "fields", "fields lists no field");
  std::vector<std::string> candidates;
  for (const auto& [n, data] : p.fields()) {
    if (std::holds_alternative<std::vector<scalar>>(data) || std::holds_alternative<std::vector<Vec3>>(data))
      candidates.push_back(n);
  }
  for (const auto& f : fields) {
    if (std::find(candidates.begin(), candidates.end(), f) == candidates.end()) {
      std::string msg =
          p.hasField(f) ? "field '" + f + "' is not a scalar or vector field" : "unknown field '" + f + "'";
      const auto close = closestMatches(f, candidates);
      if (!close.empty()) msg += "; did you mean '" + close[0] + "'?";
      msg += "  fields:";
      for (const auto& n : candidates) msg += " " + n;
      badEntry(dict, "fields", msg);
    }
    if (std::any_of(outputs_.begin(), outputs_.end(), [&](const Output& o) { return o.field == f; }))
      badEntry(dict, "fields", "field '" + f + "' is listed twice");
    Output o;
    o.field = f;
    o.vector = std::holds_alternative<std::vector<Vec3>>(p.fields().at(f));
    o.s.assign(locations_.size(), nan);
    o.v.assign(locations_.size(), Vec3::Constant(nan));
    o.out = openOutput(f + ".dat");
    std::ostream& os = *o.out;
    os << std::setprecision(12);
    os << "# probes: " << f << " as the Shepard average of the particles of types (";
    for (std::size_t k = 0; k < particleTypes_.size(); ++k) os << (k ? " " : "") << particleTypes_[k];
    os << ") within " << radius_ << " m (" << radius_ / c.particleSpacing()
       << " l0) of each probe, Wendland C2 weight\n# nan: no such particle within the radius\n";
    for (std::size_t k = 0; k < locations_.size(); ++k)
      os << "# Probe " << k << ' ' << vectorText(locations_[k]) << '\n';
    os << "# Time";
    for (std::size_t k = 0; k < locations_.size(); ++k) os << ' ' << f << k;
    os << '\n';
    os.flush();
    outputs_.push_back(std::move(o));
  }
}

std::vector<KeywordInfo> Probes::keywords() {
  return {locationsKw.info(), fieldsKw.info(), radiusKw.info(), typesKw.info(), writeEveryKw.info()};
}

const Probes::Output& Probes::output(const std::string& field) const {
  for (const auto& o : outputs_)
    if (o.field == field) return o;
  throw FatalError("probes '" + name_ + "' does not sample '" + field + "'");
}

const std::vector<scalar>& Probes::scalarValues(const std::string& field) const { return output(field).s; }
const std::vector<Vec3>& Probes::vectorValues(const std::string& field) const { return output(field).v; }

void Probes::sample() {
  const ParticleSet& p = case_.particles();
  const int dim = p.dimension();
  const std::size_t nProbes = locations_.size();
  std::vector<char> sampled(p.typeNames().size(), 0);
  for (const auto& t : particleTypes_) {
    const label k = p.findType(t);
    if (k >= 0) sampled[k] = 1;
  }
  std::vector<const std::vector<scalar>*> sf(outputs_.size(), nullptr);
  std::vector<const std::vector<Vec3>*> vf(outputs_.size(), nullptr);
  for (std::size_t f = 0; f < outputs_.size(); ++f) {
    if (outputs_[f].vector)
      vf[f] = &p.field<Vec3>(outputs_[f].field);
    else
      sf[f] = &p.field<scalar>(outputs_[f].field);
    std::fill(outputs_[f].s.begin(), outputs_[f].s.end(), 0);
    std::fill(outputs_[f].v.begin(), outputs_[f].v.end(), Vec3::Zero());
  }
  weightSum_.assign(nProbes, 0);

  // Probes are few: one pass over the particles, a particle outside the box
  // around all the probes costs a comparison or two.
  Vec3 lo = Vec3::Constant(std::numeric_limits<scalar>::infinity()), hi = -lo;
  for (const auto& x : locations_) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  lo.array() -= radius_;
  hi.array() += radius_;
  const scalar r2max = radius_ * radius_, invR = 1 / radius_;
  const auto& x = p.positions();
  const auto& type = p.types();
  // First the particles inside the box (selectIndices: on all threads,
  // without a branch; the box is small, most particles are out), then those
  // of a sampled type among them.
  static_assert(sizeof(Vec3) == 3 * sizeof(scalar));
  const scalar* xs = x.empty() ? nullptr : x[0].data();
  const scalar lz = dim == 3 ? lo[2] : -std::numeric_limits<scalar>::infinity();
  const scalar hz = dim == 3 ? hi[2] : std::numeric_limits<scalar>::infinity();
  const std::size_t n = selectIndices(p.size(), inBox_, [&](std::size_t i) {
    const scalar px = xs[3 * i], py = xs[3 * i + 1], pz = dim == 3 ? xs[3 * i + 2] : 0;
    return (px >= lo[0]) & (px <= hi[0]) & (py >= lo[1]) & (py <= hi[1]) & (pz >= lz) & (pz <= hz);
  });
  const label* in = inBox_.data();
  for (std::size_t c = 0; c < n; ++c) {
    const std::size_t i = static_cast<std::size_t>(in[c]);
    if (type[i] < 0 || static_cast<std::size_t>(type[i]) >= sampled.size() || !sampled[type[i]]) continue;
    for (std::size_t k = 0; k < nProbes; ++k) {
      scalar r2 = 0;
      for (int d = 0; d < dim; ++d) r2 += (x[i][d] - locations_[k][d]) * (x[i][d] - locations_[k][d]);
      if (r2 >= r2max) continue;
      const scalar q = std::sqrt(r2) * invR, a = 1 - q;
      const scalar w = a * a * a * a * (1 + 4 * q);
      weightSum_[k] += w;
      for (std::size_t f = 0; f < outputs_.size(); ++f) {
        if (vf[f])
          outputs_[f].v[k] += w * (*vf[f])[i];
        else
          outputs_[f].s[k] += w * (*sf[f])[i];
      }
    }
  }
  // The sums over the ranks of a parallel run.
  if (const Communicator& comm = Communicator::world(); comm.parallel()) {
    comm.sum(weightSum_.data(), weightSum_.size());
    for (auto& o : outputs_) {
      if (o.vector)
        comm.sum(o.v.data()->data(), 3 * o.v.size());
      else
        comm.sum(o.s.data(), o.s.size());
    }
  }
  for (auto& o : outputs_) {
    for (std::size_t k = 0; k < nProbes; ++k) {
      const scalar wSum = weightSum_[k];
      if (wSum > 0) {
        o.s[k] /= wSum;
        o.v[k] /= wSum;
      } else {
        o.s[k] = nan;
        o.v[k] = Vec3::Constant(nan);
      }
    }
  }
}

void Probes::execute() {
  const Time& time = case_.time();
  if (time.timeIndex() % writeEvery_ != 0) return;
  sample();
  for (auto& o : outputs_) {
    std::ostream& os = *o.out;
    os << time.timeName();
    for (std::size_t k = 0; k < locations_.size(); ++k) {
      os << ' ';
      if (o.vector) {
        os << '(';
        for (int d = 0; d < 3; ++d) {
          if (d) os << ' ';
          writeValue(os, o.v[k][d]);
        }
        os << ')';
      } else {
        writeValue(os, o.s[k]);
      }
    }
    os << '\n';
  }
  if (flush_.due()) flushAll();
}

void Probes::flushAll() {
  for (auto& o : outputs_) o.out->flush();
}

SPUME_REGISTER(FunctionObject, Probes, "probes", "fields at points: Shepard kernel average of nearby particles")

}  // namespace Spume
