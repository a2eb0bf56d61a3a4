// Registration of densityDiffusion fourtakas (the class lives in FourtakasDiffusion.hpp, where SphFusedRates.cpp
// also finds its pair term).
#include "FourtakasDiffusion.hpp"

namespace Spume {

SPUME_REGISTER(SphDensityDiffusion, FourtakasDiffusion, FourtakasDiffusion::registeredName,
               "delta-SPH on the dynamic density (Fourtakas et al. 2019)")

}  // namespace Spume
