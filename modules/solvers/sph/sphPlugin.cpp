// libsphSolver.so: the weakly compressible SPH solver and its option families.
#include "registry/PluginLoader.hpp"

SPUME_PLUGIN()
