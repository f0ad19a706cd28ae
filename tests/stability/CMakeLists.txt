# Stability tier: scenarios that must stay numerically
# sound, each with a stated expectation and a justified tolerance.
add_executable(pendular_stability_tests
  test_energy_balance.cpp
  test_non_finite.cpp
  test_extreme_samples.cpp
  test_meniscus_at_rupture.cpp
  test_timestep_limit.cpp
  test_initial_overlap.cpp
  test_physical_checks.cpp)
target_link_libraries(pendular_stability_tests PRIVATE pendular_solver GTest::gtest_main)
target_compile_definitions(pendular_stability_tests PRIVATE PENDULAR_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# Under ASan+UBSan (PENDULAR_SANITIZE, scripts/test-sanitizers.sh) the energy-balance runs
# take several times their Release time.
set(PENDULAR_STABILITY_TIMEOUT 300)
if(PENDULAR_SANITIZE)
  set(PENDULAR_STABILITY_TIMEOUT 1800)
endif()
gtest_discover_tests(pendular_stability_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT ${PENDULAR_STABILITY_TIMEOUT} LABELS stability
                                ENVIRONMENT OMP_NUM_THREADS=1)
add_test(NAME stability.impossible_run_cli
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_impossible_run_cli.sh
                 $<TARGET_FILE:pendular-solve> ${CMAKE_SOURCE_DIR})
set_tests_properties(stability.impossible_run_cli PROPERTIES TIMEOUT 120 LABELS stability
                     ENVIRONMENT OMP_NUM_THREADS=1)
