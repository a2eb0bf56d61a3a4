// liblinearSolvers.so: sparse solvers for implicit steps (the MPS pressure
// Poisson equation), selected by `solver` in system/solution.
#include "registry/PluginLoader.hpp"

SPUME_PLUGIN()
