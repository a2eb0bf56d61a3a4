// Registration of densityDiffusion molteni (the class lives in MolteniDiffusion.hpp, where SphFusedRates.cpp
// also finds its pair term).
#include "MolteniDiffusion.hpp"

namespace Spume {

SPUME_REGISTER(SphDensityDiffusion, MolteniDiffusion, MolteniDiffusion::registeredName,
               "delta-SPH (Molteni & Colagrossi 2009)")

}  // namespace Spume
