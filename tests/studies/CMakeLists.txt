# Study layer: Makefile.studies driven for real on the tiny scale (studies/scenes/tiny.toml).
# They need the solver and the post-processor, h5diff (hdf5-tools) and, for Slurm, Debian's
# slurm-wlm and munge run as root (scripts/install-deps.sh installs them).
foreach(t resume hostile_variables status slurm_campaign)
  add_test(NAME studies.${t}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
  set_tests_properties(studies.${t} PROPERTIES TIMEOUT 600 ENVIRONMENT OMP_NUM_THREADS=1)
endforeach()
