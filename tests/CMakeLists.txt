include(GoogleTest)

# Unit tests: one executable per tests/unit/test*.cpp, so a test file can be
# built and run alone. Labelled "unit".
file(GLOB SPUME_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test*.cpp)
# Sources of a plugin that a test compiles in to reach a class the plugin
# does not export: SPUME_TEST_SOURCES_<file>.
set(SPUME_TEST_SOURCES_testSphBlocks ${PROJECT_SOURCE_DIR}/modules/solvers/sph/SphBlocks.cpp)
foreach(src ${SPUME_UNIT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} ${SPUME_TEST_SOURCES_${name}})
  target_link_libraries(${name} PRIVATE spumeCore GTest::gtest GTest::gtest_main ${VTK_LIBRARIES})
  # tests/common: helpers shared by the end-to-end tests (CaseRun.hpp).
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
  target_compile_definitions(${name} PRIVATE
    SPUME_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    SPUME_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SPUME_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name}
    PROPERTIES LABELS unit ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE;SPUME_PLUGIN_PATH=${SPUME_PLUGIN_BUILD_DIR}"
    DISCOVERY_TIMEOUT 60)
endforeach()

file(GLOB SPUME_TEST_SUBDIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${SPUME_TEST_SUBDIRS})
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
