// libkernels.so: MPS and SPH kernels, selected by `type` in a kernel dictionary.
#include "registry/PluginLoader.hpp"

SPUME_PLUGIN()
