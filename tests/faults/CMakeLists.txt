# Fault tier: a run's folder under concurrent runs, a full disk, kill -9 and read-only
# output, with real processes, real tmpfs mounts (root; a fallback is used without) and
# real HDF5 files checked with h5dump (hdf5-tools). Each takes seconds.
foreach(t run_folder full_disk kill)
  add_test(NAME faults.${t}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.sh $<TARGET_FILE:pendular-solve> ${CMAKE_SOURCE_DIR})
  set_tests_properties(faults.${t} PROPERTIES TIMEOUT 120 ENVIRONMENT OMP_NUM_THREADS=1)
endforeach()

add_executable(pendular_fault_tests test_run_writer.cpp)
target_link_libraries(pendular_fault_tests PRIVATE pendular_runfile GTest::gtest_main)
gtest_discover_tests(pendular_fault_tests TEST_PREFIX faults. DISCOVERY_TIMEOUT 60)
