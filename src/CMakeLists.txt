# libspumeCore: every subfolder's sources. Globbed so that a new class file
# pair needs no edit here.
file(GLOB_RECURSE SPUME_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(spumeCore SHARED ${SPUME_CORE_SOURCES})
target_include_directories(spumeCore PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}>)
target_link_libraries(spumeCore
  PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX ${CMAKE_DL_LIBS}
  PRIVATE ${VTK_LIBRARIES})
configure_file(core/buildConfig.hpp.in core/buildConfig.hpp @ONLY)
install(TARGETS spumeCore LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
