// libfunctionObjects.so: measurements selected in controlDict's `functions`.
#include "registry/PluginLoader.hpp"

SPUME_PLUGIN()
