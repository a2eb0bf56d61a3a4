// libmpsSolver.so: the MPS solvers and their option families.
#include "registry/PluginLoader.hpp"

SPUME_PLUGIN()
