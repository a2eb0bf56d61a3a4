// A valid plugin that registers nothing: loading it is a warning.
#include "registry/PluginLoader.hpp"

SPUME_PLUGIN()
