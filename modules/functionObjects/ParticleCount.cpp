#include "ParticleCount.hpp"

#include "dictionary/Keyword.hpp"
#include "parallel/Communicator.hpp"

namespace Spume {

namespace {
const auto boxKw =
    Keyword<std::vector<Vec3>>::required("box", "m", "two opposite corners ((xmin ymin zmin) (xmax ymax zmax))");
const Keyword<word> typeKw{"particleType", "fluid", "-", "which particles to count"};
}  // namespace

ParticleCount::ParticleCount(const std::string& name, const Dictionary& dict, Case& c)
    : FunctionObject(name, dict, c), type_(typeKw.read(dict)) {
  const auto box = boxKw.read(dict);
  if (box.size() != 2)
    throw FatalIOError("particleCount: box takes two corners ((xmin ymin zmin) (xmax ymax zmax))",
                       dict.lookupEntry("box"));
  min_ = box[0].cwiseMin(box[1]);
  max_ = box[0].cwiseMax(box[1]);
  openOutput(out_, "particleCount.dat");
  out_ << "# particleCount of type " << type_ << " in box (" << min_.transpose() << ") (" << max_.transpose()
       << ")\n# Time count\n";
}

std::vector<KeywordInfo> ParticleCount::keywords() { return {boxKw.info(), typeKw.info()}; }

void ParticleCount::execute() {
  const auto& p = case_.particles();
  const label type = p.findType(type_);
  const auto& x = p.positions();
  const auto& t = p.types();
  std::size_t n = 0;
  const int dim = p.dimension();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (t[i] != type) continue;
    bool inside = true;
    for (int d = 0; d < dim; ++d) inside = inside && x[i][d] >= min_[d] && x[i][d] <= max_[d];
    n += inside;
  }
  count_ = static_cast<std::size_t>(Communicator::world().sum(static_cast<std::int64_t>(n)));
  n = count_;
  out_ << Time::timeName(case_.time().value()) << ' ' << n << '\n';
  if (flush_.due()) out_.flush();
}

SPUME_REGISTER(FunctionObject, ParticleCount, "particleCount", "number of particles of a type inside a box")

}  // namespace Spume
