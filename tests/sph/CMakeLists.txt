# The SPH verification cases (label verification): the long runs of
# testSphRuns, which skips them unless SPUME_VERIFICATION is set.
add_test(NAME sphVerification.hydrostatic COMMAND testSphRuns --gtest_filter=SphVerification.*)
set_tests_properties(sphVerification.hydrostatic PROPERTIES LABELS verification
  ENVIRONMENT "SPUME_VERIFICATION=1;OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE;SPUME_PLUGIN_PATH=${SPUME_PLUGIN_BUILD_DIR}")
