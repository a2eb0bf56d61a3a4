# libparallel.so: MPI's communicator and Zoltan's partitioner, loaded by
# `spumeRun -parallel` only (a serial run never loads MPI).
find_package(MPI REQUIRED COMPONENTS CXX)
find_path(ZOLTAN_INCLUDE_DIR zoltan.h PATH_SUFFIXES trilinos REQUIRED)
find_library(ZOLTAN_LIBRARY NAMES trilinos_zoltan zoltan REQUIRED)
spume_add_plugin(parallel
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/MpiCommunicator.cpp ${CMAKE_CURRENT_SOURCE_DIR}/ZoltanPartitioner.cpp
  LIBS ${ZOLTAN_LIBRARY} MPI::MPI_CXX)
target_include_directories(parallel PRIVATE ${ZOLTAN_INCLUDE_DIR})
