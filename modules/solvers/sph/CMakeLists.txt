# libsphSolver.so: weakly compressible SPH (`wcsph`) with its option families
# (wall treatment, density diffusion, viscosity, time integration) registered
# by name.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
spume_add_plugin(sphSolver SOURCES ${sources})
# The pair terms select with `?:` rather than branch (vr < 0 of the artificial
# viscosity); without trapping math the compiler may compute both sides, so
# their loop vectorises (SphPairLoop.hpp). No code here reads FP exceptions.
target_compile_options(sphSolver PRIVATE -fno-trapping-math)
# GCC notes that a function returning an AVX-512 vector outside an AVX-512
# function changes the ABI: the pair terms are templates inlined into the
# AVX-512 rows (SphPairSimd.hpp) and never cross a library boundary.
target_compile_options(sphSolver PRIVATE -Wno-psabi)
# The families' headers (SphOptions.hpp, SphPairTerm.hpp, SphContext.hpp)
# for plugins that add SPH models: target_link_libraries(myPlugin PRIVATE
# sphSolverHeaders).
add_library(sphSolverHeaders INTERFACE)
target_include_directories(sphSolverHeaders INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
