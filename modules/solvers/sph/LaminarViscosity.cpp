// Registration of viscosity laminar (the class lives in LaminarViscosity.hpp, where SphFusedRates.cpp
// also finds its pair term).
#include "LaminarViscosity.hpp"

namespace Spume {

SPUME_REGISTER(SphViscosity, LaminarViscosity, LaminarViscosity::registeredName,
               "laminar viscosity (Morris, Fox & Zhu 1997)")

}  // namespace Spume
