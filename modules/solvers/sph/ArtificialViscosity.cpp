// Registration of viscosity artificial (the class lives in ArtificialViscosity.hpp, where SphFusedRates.cpp
// also finds its pair term).
#include "ArtificialViscosity.hpp"

namespace Spume {

SPUME_REGISTER(SphViscosity, ArtificialViscosity, ArtificialViscosity::registeredName,
               "Monaghan (1992) artificial viscosity")

}  // namespace Spume
