# liblinearSolvers-amg.so: the `amg` linear solver (hypre's BoomerAMG), a
# plugin of its own so that only a case naming `amg` loads hypre and MPI
# (the registry tries lib<family plugin>-<model>.so for a model it lacks).
find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre REQUIRED)
find_library(HYPRE_LIBRARY HYPRE REQUIRED)
find_package(MPI REQUIRED COMPONENTS CXX)
spume_add_plugin(linearSolvers-amg SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/BoomerAmg.cpp LIBS ${HYPRE_LIBRARY} MPI::MPI_CXX)
target_include_directories(linearSolvers-amg PRIVATE ${HYPRE_INCLUDE_DIR})
