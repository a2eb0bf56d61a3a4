include(GoogleTest)

# Unit tests: one executable per tests/unit/test*.cpp, so a test file can be
# built and run alone. Labelled "unit", except the end-to-end runs below.
file(GLOB SPUME_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test*.cpp)
# End-to-end runs (spumeGen and spumeRun on a case) take seconds to minutes
# where a unit takes milliseconds: labelled "run" so that `ctest -L unit`
# stays quick. Whole files here; single tests of a unit file by the gtest
# filter SPUME_RUN_TESTS_<file>.
set(SPUME_RUN_TEST_FILES testParallel testBadInput testKeywordSweep testBodyForces testBoundaries testChannelFlows testMovingWalls testMpsDistanceWall testStlScenes testTutorials testDriver testMpsPlugins testSphPlugins testSphRuns testStability)
# End-to-end runs of minutes (not in CI): labelled "long".
set(SPUME_LONG_TEST_FILES testNoLeaks)
set(SPUME_RUN_TESTS_testRegions "Regions.SpumeGenReportsEachRegionAndUnknownTypes:Regions.SpumeGenRefusesABrokenStl")
# Sources of a plugin that a test compiles in to reach a class the plugin
# does not export: SPUME_TEST_SOURCES_<file>.
set(SPUME_TEST_SOURCES_testSphBlocks ${PROJECT_SOURCE_DIR}/modules/solvers/sph/SphBlocks.cpp)
# spumeStudy's sources but its main(); the study runs are end-to-end.
file(GLOB SPUME_TEST_SOURCES_testStudy ${PROJECT_SOURCE_DIR}/applications/spumeStudy/*.cpp)
list(FILTER SPUME_TEST_SOURCES_testStudy EXCLUDE REGEX "/main\\.cpp$")
set(SPUME_RUN_TESTS_testStudy "StudyRuns.*")
function(spume_discover_tests target label)
  gtest_discover_tests(${target} ${ARGN} PROPERTIES LABELS ${label}
    ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE;SPUME_PLUGIN_PATH=${SPUME_PLUGIN_BUILD_DIR}"
    DISCOVERY_TIMEOUT 60)
endfunction()
foreach(src ${SPUME_UNIT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} ${SPUME_TEST_SOURCES_${name}})
  target_link_libraries(${name} PRIVATE spumeCore GTest::gtest GTest::gtest_main ${VTK_LIBRARIES})
  # tests/common: helpers shared by the end-to-end tests (CaseRun.hpp).
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
  if(name STREQUAL "testStudy")
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/applications/spumeStudy)
  endif()
  target_compile_definitions(${name} PRIVATE
    SPUME_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    SPUME_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SPUME_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(name IN_LIST SPUME_LONG_TEST_FILES)
    spume_discover_tests(${name} long)
  elseif(name IN_LIST SPUME_RUN_TEST_FILES)
    spume_discover_tests(${name} run)
  elseif(DEFINED SPUME_RUN_TESTS_${name})
    spume_discover_tests(${name} unit TEST_FILTER "-${SPUME_RUN_TESTS_${name}}")
    spume_discover_tests(${name} run TEST_FILTER "${SPUME_RUN_TESTS_${name}}")
  else()
    spume_discover_tests(${name} unit)
  endif()
endforeach()

file(GLOB SPUME_TEST_SUBDIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${SPUME_TEST_SUBDIRS})
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
