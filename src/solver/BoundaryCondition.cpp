#include "solver/BoundaryCondition.hpp"

namespace Spume {

std::vector<std::unique_ptr<BoundaryCondition>> BoundaryCondition::list(Case& c) {
  std::vector<std::unique_ptr<BoundaryCondition>> out;
  if (!c.hasDict("constant/boundaries")) return out;
  const Dictionary& d = c.dict("constant/boundaries");
  for (const auto& e : d.entries()) {
    if (e->keyword() == "FoamFile") continue;
    if (!e->isDict()) throw FatalIOError("constant/boundaries: '" + e->keyword() + "' is not a dictionary", *e);
    e->markUsed();
    out.push_back(Table::New(e->dict(), "type", e->keyword(), e->dict(), c));
  }
  return out;
}

BoundaryCondition::BoundaryCondition(const std::string& name, const Dictionary& dict, Case& c)
    : name_(name), dict_(dict), case_(c) {}

}  // namespace Spume
