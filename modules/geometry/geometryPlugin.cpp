// libgeometry.so: the solids that regions fill and distance-function walls
// are built from, selected by `type` (spumeInfo -family solid).
#include "registry/PluginLoader.hpp"

SPUME_PLUGIN()
