// Needs a function that no library defines, so dlopen(RTLD_NOW) fails.
#include "registry/PluginLoader.hpp"

extern "C" int spumeTestSymbolThatDoesNotExist();
extern "C" __attribute__((visibility("default"))) int spumeTestUseIt() { return spumeTestSymbolThatDoesNotExist(); }

SPUME_PLUGIN()
