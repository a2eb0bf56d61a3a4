file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
spume_add_plugin(linearSolvers SOURCES ${sources} LIBS ${CHOLMOD_LIBRARY})
target_include_directories(linearSolvers PRIVATE ${CHOLMOD_INCLUDE_DIR})
