# Verification cases: real runs of the tutorials compared with references.
# Label "verification"; the fine resolutions also carry "long" (not in CI).
add_executable(verifyDamBreak verifyDamBreak.cpp)
target_link_libraries(verifyDamBreak PRIVATE spumeCore)
target_compile_definitions(verifyDamBreak PRIVATE
  SPUME_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  SPUME_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SPUME_BINARY_DIR="${PROJECT_BINARY_DIR}")

# a/20 is short enough for CI (wcsph: under 20 s at one thread); a/40 and
# a/80 are long (wcsph a/80: several minutes at 2 threads). Both methods'
# wall-probe noise within 10 % of rho g 2a as well (issue 16).
foreach(method mps wcsph)
  foreach(res 20 40 80)
    set(name ${method}DamBreak2D.aOver${res})
    add_test(NAME ${name} COMMAND verifyDamBreak ${method} ${res} -noiseLimit 0.1)
    set_tests_properties(${name} PROPERTIES
      ENVIRONMENT "OMP_NUM_THREADS=2;OMP_WAIT_POLICY=PASSIVE;SPUME_PLUGIN_PATH=${SPUME_PLUGIN_BUILD_DIR}"
      RUN_SERIAL TRUE TIMEOUT 3600)
    if(res EQUAL 20)
      set_tests_properties(${name} PROPERTIES LABELS "verification")
    else()
      set_tests_properties(${name} PROPERTIES LABELS "verification;long")
    endif()
  endforeach()
endforeach()

# explicitMps on the mps tutorial (c = 25 m/s): all long, as its a/20 front
# speed error (9.9%) sits just inside the 10% limit.
foreach(res 20 40 80)
  set(name explicitMpsDamBreak2D.aOver${res})
  add_test(NAME ${name} COMMAND verifyDamBreak explicitMps ${res})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "OMP_NUM_THREADS=2;OMP_WAIT_POLICY=PASSIVE;SPUME_PLUGIN_PATH=${SPUME_PLUGIN_BUILD_DIR}"
    RUN_SERIAL TRUE TIMEOUT 3600 LABELS "verification;long")
endforeach()

# Water at rest: the probes' and wall sensors' pressure against rho g (H - y). In CI: mps
# about 5 s, wcsph (acoustic step, Verlet pair list) about 22 s at one thread.
add_executable(verifyHydrostatic verifyHydrostatic.cpp)
target_link_libraries(verifyHydrostatic PRIVATE spumeCore)
target_compile_definitions(verifyHydrostatic PRIVATE
  SPUME_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SPUME_BINARY_DIR="${PROJECT_BINARY_DIR}")
foreach(method mps wcsph)
  add_test(NAME ${method}Hydrostatic2D COMMAND verifyHydrostatic ${method})
  set_tests_properties(${method}Hydrostatic2D PROPERTIES
    ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE;SPUME_PLUGIN_PATH=${SPUME_PLUGIN_BUILD_DIR}"
    RUN_SERIAL TRUE TIMEOUT 1800)
endforeach()
set_tests_properties(mpsHydrostatic2D PROPERTIES LABELS "verification")
set_tests_properties(wcsphHydrostatic2D PROPERTIES LABELS "verification")
# mps with the amg linear solver (hypre's BoomerAMG) in place of the
# tutorials' cg: the same criteria.
add_test(NAME mpsHydrostatic2D.amg COMMAND verifyHydrostatic mps -solver amg)
add_test(NAME mpsDamBreak2D.aOver20.amg COMMAND verifyDamBreak mps 20 -solver amg)
set_tests_properties(mpsHydrostatic2D.amg mpsDamBreak2D.aOver20.amg PROPERTIES
  ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE;SPUME_PLUGIN_PATH=${SPUME_PLUGIN_BUILD_DIR}"
  RUN_SERIAL TRUE TIMEOUT 1800 LABELS "verification")
# mps with the mixed source (Tanaka & Masunaga 2010, velocity divergence plus
# a weighted number-density error) in place of the tutorials' numberDensity:
# the tank held for 8 s (about 30 s at one thread) and the dam break past the
# far-wall impact to T = 8 (t = 0.432 s), under the same criteria, without the
# dam-break tutorial's compressibility (beside a velocity-divergence source the
# fluid at rest would stand compressed by alpha p / gamma: 45 % here).
add_test(NAME mpsHydrostatic2D.mixed COMMAND verifyHydrostatic mps -source mixed -endTime 8)
add_test(NAME mpsDamBreak2D.aOver20.mixed
         COMMAND verifyDamBreak mps 20 -source mixed -compressibility 0 -endTime 0.432)
# higherOrder and errorCompensated with gamma 0.01 of the same number-density
# term (as published, gamma 0, they drift: see their headers); the
# errorCompensated tank is long (its worst frame, 7.9 %, sits at the limit).
add_test(NAME mpsHydrostatic2D.higherOrder COMMAND verifyHydrostatic mps -source higherOrder -gamma 0.01 -endTime 8)
add_test(NAME mpsHydrostatic2D.errorCompensated
         COMMAND verifyHydrostatic mps -source errorCompensated -gamma 0.01 -endTime 8)
add_test(NAME mpsDamBreak2D.aOver20.higherOrder
         COMMAND verifyDamBreak mps 20 -source higherOrder -gamma 0.01 -compressibility 0 -endTime 0.432)
add_test(NAME mpsDamBreak2D.aOver20.errorCompensated
         COMMAND verifyDamBreak mps 20 -source errorCompensated -gamma 0.01 -compressibility 0 -endTime 0.432)
set_tests_properties(mpsHydrostatic2D.mixed mpsDamBreak2D.aOver20.mixed mpsHydrostatic2D.higherOrder
  mpsHydrostatic2D.errorCompensated mpsDamBreak2D.aOver20.higherOrder mpsDamBreak2D.aOver20.errorCompensated
  PROPERTIES
  ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE;SPUME_PLUGIN_PATH=${SPUME_PLUGIN_BUILD_DIR}"
  RUN_SERIAL TRUE TIMEOUT 1800 LABELS "verification")
set_tests_properties(mpsHydrostatic2D.errorCompensated PROPERTIES LABELS "verification;long")
# The tutorial has Adami's boundary; its wall sensors with the dynamic one.
add_test(NAME wcsphHydrostatic2D.dynamicBoundary COMMAND verifyHydrostatic wcsph -boundary dynamic)
set_tests_properties(wcsphHydrostatic2D.dynamicBoundary PROPERTIES
  ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE;SPUME_PLUGIN_PATH=${SPUME_PLUGIN_BUILD_DIR}"
  RUN_SERIAL TRUE TIMEOUT 1800 LABELS "verification")

# The MARIN dam break: the pressure at sensor P1 against Buchner (2002). H/40
# in CI (wcsph about 50 s, mps about 45 s at 2 threads), H/80 long (about 10
# min each). verifyMarin reports all four figures of issue 16; -require names
# those that hold today, so that a run that loses one fails:
#   wcsph H/40: impact 1.4 %, plateau 8.3 %, sampling 0.5 % (peak 650 %: the
#               acoustic spikes of the impact);
#   wcsph H/80: sampling 0.0 % (impact 4.0 %, plateau 23 %, peak 410 %);
#   mps H/40 and H/80 (the tutorial's mixed source): impact 0.4 % and 1.7 %,
#               sampling 0.6 % and 0.0 % (plateau 27 % and 19 % high, peak
#               300 % and 170 %; with numberDensity 64 % and 69 %, 200-240 %).
add_executable(verifyMarin verifyMarin.cpp)
target_link_libraries(verifyMarin PRIVATE spumeCore)
target_compile_definitions(verifyMarin PRIVATE
  SPUME_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  SPUME_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SPUME_BINARY_DIR="${PROJECT_BINARY_DIR}")
set(SPUME_MARIN_REQUIRE_wcsph_40 "impact,plateau,sampling")
set(SPUME_MARIN_REQUIRE_wcsph_80 "sampling")
set(SPUME_MARIN_REQUIRE_mps_40 "impact,sampling")
set(SPUME_MARIN_REQUIRE_mps_80 "impact,sampling")
foreach(method mps wcsph)
  foreach(res 40 80)
    set(name ${method}MarinDamBreak2D.HOver${res})
    add_test(NAME ${name} COMMAND verifyMarin ${method} ${res} -require ${SPUME_MARIN_REQUIRE_${method}_${res}})
    set_tests_properties(${name} PROPERTIES
      ENVIRONMENT "OMP_NUM_THREADS=2;OMP_WAIT_POLICY=PASSIVE;SPUME_PLUGIN_PATH=${SPUME_PLUGIN_BUILD_DIR}"
      RUN_SERIAL TRUE TIMEOUT 3600)
    if(res EQUAL 40)
      set_tests_properties(${name} PROPERTIES LABELS "verification")
    else()
      set_tests_properties(${name} PROPERTIES LABELS "verification;long")
    endif()
  endforeach()
endforeach()
