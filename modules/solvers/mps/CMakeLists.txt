# libmpsSolver.so: semi-implicit MPS (`mps`) and explicit MPS (`explicitMps`),
# with the MPS option families (source term, free surface, gradient,
# Laplacian) registered by name.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
spume_add_plugin(mpsSolver SOURCES ${sources})
# The families' headers (MpsOptions.hpp, MpsContext.hpp) for plugins that add
# MPS models: target_link_libraries(myPlugin PRIVATE mpsSolverHeaders).
add_library(mpsSolverHeaders INTERFACE)
target_include_directories(mpsSolverHeaders INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
