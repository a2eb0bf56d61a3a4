# Parser robustness: truncated and mutated sample dictionaries fed to the
# parser under AddressSanitizer and UndefinedBehaviorSanitizer. The dictionary
# sources are compiled into the test itself so that they are instrumented
# (spumeCore is not).
if(SPUME_SANITIZE)
  file(GLOB SPUME_DICTIONARY_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/dictionary/*.cpp)
  add_executable(fuzzDictionary fuzzDictionary.cpp ${SPUME_DICTIONARY_SOURCES}
                                ${PROJECT_SOURCE_DIR}/src/core/error.cpp)
  target_include_directories(fuzzDictionary PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_BINARY_DIR}/src)
  set(SPUME_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  # libstdc++ <regex> trips a false -Wmaybe-uninitialized under the sanitizers.
  target_compile_options(fuzzDictionary PRIVATE ${SPUME_SANITIZER_FLAGS} -O1 -g -Wno-maybe-uninitialized)
  target_link_options(fuzzDictionary PRIVATE ${SPUME_SANITIZER_FLAGS})
  target_link_libraries(fuzzDictionary PRIVATE Eigen3::Eigen GTest::gtest GTest::gtest_main)
  target_compile_definitions(fuzzDictionary PRIVATE SPUME_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data")
  gtest_discover_tests(fuzzDictionary
    PROPERTIES LABELS unit TIMEOUT 120 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1"
    DISCOVERY_TIMEOUT 60)
endif()

# STL robustness: the STL reader and surface checks under the sanitizers, the
# same way (VTK itself is not instrumented).
if(SPUME_SANITIZE)
  add_executable(fuzzStl fuzzStl.cpp ${PROJECT_SOURCE_DIR}/modules/geometry/TriangleSurface.cpp
                         ${PROJECT_SOURCE_DIR}/src/core/error.cpp)
  target_include_directories(fuzzStl PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/modules/geometry
                                             ${PROJECT_SOURCE_DIR}/tests/common)
  target_compile_options(fuzzStl PRIVATE ${SPUME_SANITIZER_FLAGS} -O1 -g -Wno-maybe-uninitialized)
  target_link_options(fuzzStl PRIVATE ${SPUME_SANITIZER_FLAGS})
  find_package(CGAL REQUIRED)
  target_link_libraries(fuzzStl PRIVATE Eigen3::Eigen OpenMP::OpenMP_CXX CGAL::CGAL ${VTK_LIBRARIES} GTest::gtest
                                        GTest::gtest_main)
  gtest_discover_tests(fuzzStl
    PROPERTIES LABELS unit TIMEOUT 300 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0"
    DISCOVERY_TIMEOUT 60)
endif()
