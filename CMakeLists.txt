cmake_minimum_required(VERSION 3.25)
project(Spume VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

option(SPUME_BUILD_TESTS "Build the unit tests and verification cases" ON)
option(SPUME_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(SPUME_SANITIZE "Build the parser fuzz test with ASan and UBSan" ON)
# Off by default: binaries then run on any x86-64, and the hot loops that
# have an AVX-512 build of their own (wcsph's pair rows, the SPH kernels'
# row values: core/simd.hpp) take it at run time where the CPU has it. On:
# the rest of the code for this CPU only too; binaries then need this CPU.
option(SPUME_NATIVE "Optimise for the building machine's CPU (-march=native)" OFF)
if(SPUME_NATIVE)
  add_compile_options(-march=native)
endif()

add_compile_options(-Wall -Wextra)
# No errno from sqrt and friends (nothing reads it): their loops can then be
# vectorised, as the kernels' row calls are.
add_compile_options(-fno-math-errno)

# Layout of the build tree mirrors an install: bin/, lib/, lib/spume/ (plugins).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(SPUME_PLUGIN_BUILD_DIR ${CMAKE_BINARY_DIR}/lib/spume)
include(GNUInstallDirs)
set(SPUME_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_FULL_LIBDIR}/spume)
set(CMAKE_INSTALL_RPATH "${CMAKE_INSTALL_FULL_LIBDIR}")

find_package(OpenMP REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOGeometry)
find_package(Boost 1.74 REQUIRED)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)

include(cmake/SpumePlugin.cmake)

add_subdirectory(src)
add_subdirectory(applications)
add_subdirectory(modules)

if(SPUME_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

install(DIRECTORY etc/ DESTINATION ${CMAKE_INSTALL_DATADIR}/spume/etc)
