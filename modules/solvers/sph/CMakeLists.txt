# libsphSolver.so: weakly compressible SPH (`wcsph`) with its option families
# (wall treatment, density diffusion, viscosity, time integration) registered
# by name.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
spume_add_plugin(sphSolver SOURCES ${sources})
