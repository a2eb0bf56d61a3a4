#include "FieldMinMax.hpp"

#include <cmath>
#include <iomanip>
#include <limits>

#include "SensorSupport.hpp"
#include "dictionary/Keyword.hpp"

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
  out_.open(outputDir() / "fieldMinMax.dat");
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
  out_ << Time::timeName(case_.time().value());
  for (const auto& f : fields_) {
    bool any = false;
    if (f.vector) {
      const auto& v = p.field<Vec3>(f.name);
      scalar m2 = 0;
      for (std::size_t i = 0; i < n; ++i)
        if (sensors::isType(types_, t[i])) m2 = std::max(m2, v[i].squaredNorm()), any = true;
      out_ << ' ' << (any ? std::sqrt(m2) : nan);
    } else {
      const auto& s = p.field<scalar>(f.name);
      scalar lo = std::numeric_limits<scalar>::infinity(), hi = -lo;
      for (std::size_t i = 0; i < n; ++i)
        if (sensors::isType(types_, t[i])) lo = std::min(lo, s[i]), hi = std::max(hi, s[i]), any = true;
      out_ << ' ' << (any ? lo : nan) << ' ' << (any ? hi : nan);
    }
  }
  out_ << '\n';
  if (flush_.due()) out_.flush();
}

SPUME_REGISTER(FunctionObject, FieldMinMax, "fieldMinMax",
               "min and max of scalar fields, largest magnitude of vector fields, over chosen particle types")

}  // namespace Spume
