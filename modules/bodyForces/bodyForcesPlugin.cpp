// libbodyForces.so: uniform and oscillating accelerations of the fluid.
#include "registry/PluginLoader.hpp"

SPUME_PLUGIN()
