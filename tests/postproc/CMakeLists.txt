# Tests of the post-processing library (postproc/): closed forms, exact recovery and
# statistical coverage of the Mohr-Coulomb fits, peak detection on synthetic curves, the
# campaign layer on synthetic runs (under a few seconds together), and real run files made
# by the solver in the test itself (pendular_post_run_tests: a few seconds).
add_executable(pendular_post_tests test_mohr_coulomb.cpp test_peak.cpp test_campaign.cpp
                                  test_accuracy.cpp test_text_table.cpp)
target_link_libraries(pendular_post_tests PRIVATE pendular_post GTest::gtest_main)
gtest_discover_tests(pendular_post_tests TEST_PREFIX postproc. DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1)

add_executable(pendular_post_run_tests test_run_file.cpp test_malformed_runs.cpp
                                       test_summary_table.cpp)
target_link_libraries(pendular_post_run_tests PRIVATE pendular_post GTest::gtest_main)
target_compile_definitions(pendular_post_run_tests PRIVATE
  PENDULAR_SOLVE="$<TARGET_FILE:pendular-solve>" PENDULAR_POST="$<TARGET_FILE:pendular-post>")
add_dependencies(pendular_post_run_tests pendular-solve pendular-post)
# The malformed-file cases also go through pendular-render's reader when it is built.
if(TARGET pendular-render)
  target_compile_definitions(pendular_post_run_tests PRIVATE
    PENDULAR_RENDER="$<TARGET_FILE:pendular-render>")
  add_dependencies(pendular_post_run_tests pendular-render)
endif()
# The solver runs once per test process: run the suite as one ctest test, not one per case.
add_test(NAME postproc.real_runs COMMAND pendular_post_run_tests)
set_tests_properties(postproc.real_runs PROPERTIES TIMEOUT 300 ENVIRONMENT OMP_NUM_THREADS=1)

add_executable(pendular_post_swcc_tests test_swcc.cpp)
target_link_libraries(pendular_post_swcc_tests PRIVATE GTest::gtest_main)
target_compile_definitions(pendular_post_swcc_tests PRIVATE
  PENDULAR_SOLVE="$<TARGET_FILE:pendular-solve>" PENDULAR_POST="$<TARGET_FILE:pendular-post>")
add_dependencies(pendular_post_swcc_tests pendular-solve pendular-post)
add_test(NAME postproc.swcc COMMAND pendular_post_swcc_tests)
set_tests_properties(postproc.swcc PROPERTIES TIMEOUT 300 ENVIRONMENT OMP_NUM_THREADS=1)
