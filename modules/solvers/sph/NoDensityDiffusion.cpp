// Registration of densityDiffusion none (the class lives in NoDensityDiffusion.hpp, where SphFusedRates.cpp
// also finds its pair term).
#include "NoDensityDiffusion.hpp"

namespace Spume {

SPUME_REGISTER(SphDensityDiffusion, NoDensityDiffusion, NoDensityDiffusion::registeredName, "no density diffusion")

}  // namespace Spume
