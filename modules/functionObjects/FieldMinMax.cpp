#include "FieldMinMax.hpp"

#include <cmath>
#include <iomanip>
#include <limits>

#include "SensorSupport.hpp"
#include "dictionary/Keyword.hpp"
#include "parallel/Communicator.hpp"

namespace Spume {

namespace {
const Keyword<std::vector<word>> fieldsKw{"fields", {"U", "p"}, "-", "scalar or vector particle fields"};
const Keyword<std::vector<word>> typesKw{"particleTypes", {"fluid"}, "-", "the particle types the extremes are over"};
}  // namespace

FieldMinMax::FieldMinMax(const std::string& name, const Dictionary& dict, Case& c) : FunctionObject(name, dict, c) {
  const auto& p = c.particles();
  types_ = sensors::typeFlags(p, typesKw.read(dict), dict, "particleTypes", "fieldMinMax");
  for (const auto& f : fieldsKw.read(dict)) {
    const auto it = p.fields().find(f);
    const bool scalarField = it != p.fields().end() && std::holds_alternative<std::vector<scalar>>(it->second);
    const bool vectorField = it != p.fields().end() && std::holds_alternative<std::vector<Vec3>>(it->second);
    if (!scalarField && !vectorField) {
      std::string msg = "fieldMinMax: no scalar or vector field '" + f + "'; the particles have:";
      for (const auto& [n, data] : p.fields())
        if (std::holds_alternative<std::vector<scalar>>(data) || std::holds_alternative<std::vector<Vec3>>(data))
          msg += " " + n;
      throw FatalIOError(msg, dict.found("fields") ? dict.lookupEntry("fields") : *dict.findEntry("type"));
    }
    fields_.push_back({f, vectorField});
  }
  openOutput(out_, "fieldMinMax.dat");
  out_ << std::setprecision(10) << "# fieldMinMax over the particles of types";
  for (const auto& t : typesKw.read(dict)) out_ << " " << t;
  out_ << "\n# nan: no such particle\n# Time";
  for (const auto& f : fields_)
    out_ << (f.vector ? " " + f.name + "_magMax" : " " + f.name + "_min " + f.name + "_max");
  out_ << "\n";
}

std::vector<KeywordInfo> FieldMinMax::keywords() { return {fieldsKw.info(), typesKw.info()}; }

void FieldMinMax::execute() {
  const auto& p = case_.particles();
  const auto& t = p.types();
  const std::size_t n = p.size();
  const scalar nan = std::numeric_limits<scalar>::quiet_NaN();
  // Per field: the smallest value (vector fields: unused), the largest (the
  // largest squared magnitude), and whether a particle was found; over the
  // ranks of a parallel run.
  const std::size_t nf = fields_.size();
  std::vector<double> lo(nf, std::numeric_limits<scalar>::infinity()), hi(2 * nf, -lo[0]);
  for (std::size_t k = 0; k < nf; ++k) {
    const auto& f = fields_[k];
    hi[nf + k] = 0;
    if (f.vector) {
      const auto& v = p.field<Vec3>(f.name);
      for (std::size_t i = 0; i < n; ++i)
        if (sensors::isType(types_, t[i])) hi[k] = std::max(hi[k], v[i].squaredNorm()), hi[nf + k] = 1;
    } else {
      const auto& s = p.field<scalar>(f.name);
      for (std::size_t i = 0; i < n; ++i)
        if (sensors::isType(types_, t[i])) lo[k] = std::min(lo[k], s[i]), hi[k] = std::max(hi[k], s[i]), hi[nf + k] = 1;
    }
  }
  const Communicator& comm = Communicator::world();
  comm.min(lo.data(), lo.size());
  comm.max(hi.data(), hi.size());
  out_ << Time::timeName(case_.time().value());
  for (std::size_t k = 0; k < nf; ++k) {
    const bool any = hi[nf + k] > 0;
    if (fields_[k].vector)
      out_ << ' ' << (any ? std::sqrt(hi[k]) : nan);
    else
      out_ << ' ' << (any ? lo[k] : nan) << ' ' << (any ? hi[k] : nan);
  }
  out_ << '\n';
  if (flush_.due()) out_.flush();
}

SPUME_REGISTER(FunctionObject, FieldMinMax, "fieldMinMax",
               "min and max of scalar fields, largest magnitude of vector fields, over chosen particle types")

}  // namespace Spume
