// libboundaries.so: the open boundaries of constant/boundaries (inflow,
// outflow), selected by `type` (spumeInfo -family boundaryCondition).
#include "registry/PluginLoader.hpp"

SPUME_PLUGIN()
