#include "geometry/Region.hpp"

#include "solver/Case.hpp"

namespace Spume {

std::unique_ptr<Region> Region::New(const Case& c, const Dictionary& dict, const std::string& name, scalar l0) {
  return Table::New(dict, "type", c, dict, name, l0);
}

Region::Region(const Case& c, const Dictionary& dict, const std::string& name, scalar l0)
    : case_(c), dict_(dict), name_(name), l0_(l0) {}

int Region::dimension() const { return case_.dimension(); }

}  // namespace Spume
