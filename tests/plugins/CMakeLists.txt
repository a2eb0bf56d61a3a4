# Plugins used only by the tests, built into lib/spume-test so that users'
# spumeInfo never lists them. Tests put that folder on SPUME_PLUGIN_PATH.
set(SPUME_TEST_PLUGIN_DIR ${CMAKE_BINARY_DIR}/lib/spume-test CACHE INTERNAL "")
function(spume_add_test_plugin target)
  spume_add_plugin(${target} ${ARGN})
  set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SPUME_TEST_PLUGIN_DIR})
endfunction()

spume_add_test_plugin(fallingParticlesSolver SOURCES FallingParticles.cpp)
spume_add_test_plugin(testFamilyModels SOURCES TestFamilyModels.cpp)
spume_add_test_plugin(testDuplicateKernel SOURCES TestDuplicateKernel.cpp)
spume_add_test_plugin(testNoAbi SOURCES TestNoAbi.cpp)
spume_add_test_plugin(testWrongAbi SOURCES TestWrongAbi.cpp)
spume_add_test_plugin(testEmpty SOURCES TestEmpty.cpp)
# A library that cannot load: it needs a symbol nobody defines.
spume_add_test_plugin(testUnresolved SOURCES TestUnresolved.cpp)
target_link_options(testUnresolved PRIVATE -Wl,--unresolved-symbols=ignore-all)

# The model template of etc/templates must build and register as shipped.
foreach(f MyKernel.hpp MyKernel.cpp)
  configure_file(${PROJECT_SOURCE_DIR}/etc/templates/kernelPlugin/${f}.template
                 ${CMAKE_CURRENT_BINARY_DIR}/template/${f} COPYONLY)
endforeach()
spume_add_test_plugin(myKernels SOURCES ${CMAKE_CURRENT_BINARY_DIR}/template/MyKernel.cpp)
# A force and a wall model for the MPS solvers, built as a third party's:
# against the solver's family headers only.
spume_add_test_plugin(testMpsModels SOURCES TestMpsModels.cpp LIBS mpsSolverHeaders)
# Pair terms for wcsph, built as a third party's: against the solver's
# family headers only.
spume_add_test_plugin(testSphTerms SOURCES TestSphTerms.cpp LIBS sphSolverHeaders)
target_compile_options(testSphTerms PRIVATE -Wno-psabi)
