// libregions.so: the regions spumeGen fills, selected by `type` in a region
// dictionary of system/particleDict.
#include "registry/PluginLoader.hpp"

SPUME_PLUGIN()
