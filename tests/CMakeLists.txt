find_package(GTest REQUIRED)
include(GoogleTest)
# Shared test set-ups (tests/support/*.hpp), for this folder and its subfolders.
include_directories(${CMAKE_CURRENT_SOURCE_DIR})

# Unit tier: closed forms and limits. Scenario tier: small dynamic cases with stated
# expectations. Regression tier: golden values on a small fixed scene. CLI tier: the
# executable's contract (exit codes, atomic outputs, messages).
add_executable(pendular_unit_tests
  unit/test_contact_law.cpp
  unit/test_pair_lanes.cpp
  unit/test_lane_transpose.cpp
  unit/test_pair_gather.cpp
  unit/test_wall_limit.cpp
  unit/test_timestep.cpp
  unit/test_neighbour_grid.cpp
  unit/test_scene.cpp
  unit/test_state_load.cpp
  unit/test_runfile.cpp)
# The engine's step against closed forms from the scene's values (scripts/mutate.sh).
target_sources(pendular_unit_tests PRIVATE unit/test_engine_values.cpp)
target_link_libraries(pendular_unit_tests PRIVATE pendular_solver GTest::gtest_main)
# One OpenMP thread per test process unless a test sets its own (ctest -j runs several
# processes on 2 cores; spinning OpenMP barriers must not compete with each other).
set(PENDULAR_TEST_ENV OMP_NUM_THREADS=1)
gtest_discover_tests(pendular_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit ENVIRONMENT "${PENDULAR_TEST_ENV}")
# The same moves and the lanes' choice built without AVX: the scalar fallback that a build
# for a machine without AVX uses is held to the same placements.
add_executable(pendular_lane_fallback_tests unit/test_lane_transpose.cpp unit/test_pair_gather.cpp)
target_compile_options(pendular_lane_fallback_tests PRIVATE -mno-avx)
target_include_directories(pendular_lane_fallback_tests PRIVATE ${CMAKE_SOURCE_DIR}/solver)
target_link_libraries(pendular_lane_fallback_tests PRIVATE Eigen3::Eigen OpenMP::OpenMP_CXX GTest::gtest_main)
# (prefixed: a build without AVX registers the same test names in both executables)
gtest_discover_tests(pendular_lane_fallback_tests TEST_PREFIX fallback. DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS unit ENVIRONMENT "${PENDULAR_TEST_ENV}")

add_executable(pendular_scenario_tests
  scenario/test_collision.cpp
  scenario/test_settling.cpp
  scenario/test_threads.cpp
  scenario/test_restart.cpp)
target_link_libraries(pendular_scenario_tests PRIVATE pendular_solver GTest::gtest_main)
gtest_discover_tests(pendular_scenario_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${PENDULAR_TEST_ENV}")

add_executable(pendular_regression_tests regression/test_small_triaxial.cpp)
target_link_libraries(pendular_regression_tests PRIVATE pendular_solver GTest::gtest_main)
target_compile_definitions(pendular_regression_tests PRIVATE PENDULAR_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(pendular_regression_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT "${PENDULAR_TEST_ENV}")

add_test(NAME cli.contract
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh $<TARGET_FILE:pendular-solve> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.contract PROPERTIES TIMEOUT 300)
# --version on every executable: code version, build type, instruction set.
set(PENDULAR_VERSIONED_EXES $<TARGET_FILE:pendular-solve>)
foreach(exe pendular-post pendular-render)
  if(TARGET ${exe})
    list(APPEND PENDULAR_VERSIONED_EXES $<TARGET_FILE:${exe}>)
  endif()
endforeach()
add_test(NAME cli.version
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_version.sh ${CMAKE_SOURCE_DIR}
                 ${PROJECT_VERSION} $<CONFIG> "${PENDULAR_ARCH}" ${CMAKE_CXX_COMPILER}
                 ${PENDULAR_VERSIONED_EXES})
set_tests_properties(cli.version PROPERTIES TIMEOUT 60)
# Hostile scene input (output names, scene paths, control characters, clouds the generation
# cannot place, repeated --set): refused before work.
add_test(NAME cli.scene_input
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_scene_input.sh $<TARGET_FILE:pendular-solve> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.scene_input PROPERTIES TIMEOUT 120)
# Progress lines in run.log and the stages' ETA (tests/cli/test_progress.sh).
add_test(NAME cli.progress
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_progress.sh $<TARGET_FILE:pendular-solve> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.progress PROPERTIES TIMEOUT 120)
# Faults: concurrent runs, full disks, kills, read-only --out (tests/faults).
add_subdirectory(faults)

if(PENDULAR_BUILD_BRIDGE AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bridge/CMakeLists.txt)
  add_subdirectory(bridge)
endif()
if(PENDULAR_BUILD_RENDER AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()

# Wet DEM: meniscus life cycle against the exact Young-Laplace solver, fusion detection,
# wet packings.
add_executable(pendular_wet_tests wet/test_meniscus_life_cycle.cpp wet/test_fusion.cpp wet/test_wet_packing.cpp
  wet/test_force_balance.cpp wet/test_bridge_models.cpp)
target_link_libraries(pendular_wet_tests PRIVATE pendular_solver GTest::gtest_main)
gtest_discover_tests(pendular_wet_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${PENDULAR_TEST_ENV}")
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/postproc/CMakeLists.txt)
  add_subdirectory(postproc)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/stability/CMakeLists.txt)
  add_subdirectory(stability)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
# Campaigns: resume after a kill, and RUNNER=slurm on a local one-node cluster.
add_subdirectory(studies)
