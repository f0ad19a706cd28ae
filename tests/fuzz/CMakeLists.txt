# Scene fuzz test: seeded mutations of the scenes in studies/ fed to the
# pendular-solve command line; every case runs or is refused (exit 2) naming the key.
# fuzz.scene drives the command line in forked copies of the driver (no per-case start-up
# of the executable); fuzz.scene_exec runs a smaller, differently seeded set through the
# pendular-solve executable itself.
add_executable(pendular_scene_fuzz scene_fuzz.cpp)
target_link_libraries(pendular_scene_fuzz PRIVATE pendular_cli)
file(GLOB PENDULAR_FUZZ_SCENES ${CMAKE_SOURCE_DIR}/studies/scenes/*.toml)
set(PENDULAR_FUZZ_SCENE_ARGS)
foreach(scene ${PENDULAR_FUZZ_SCENES})
  list(APPEND PENDULAR_FUZZ_SCENE_ARGS --scene ${scene})
endforeach()
add_test(NAME fuzz.scene
         COMMAND pendular_scene_fuzz ${PENDULAR_FUZZ_SCENE_ARGS} --cases 3000 --seed 1 --timeout 20)
add_test(NAME fuzz.scene_exec
         COMMAND pendular_scene_fuzz ${PENDULAR_FUZZ_SCENE_ARGS} --exec
                 --solve $<TARGET_FILE:pendular-solve> --cases 200 --seed 2 --timeout 20)
set_tests_properties(fuzz.scene fuzz.scene_exec PROPERTIES TIMEOUT 600 LABELS fuzz
                     ENVIRONMENT OMP_NUM_THREADS=1)
# Resolve every symbol once in the driver, not lazily in each forked case.
target_link_options(pendular_scene_fuzz PRIVATE -Wl,-z,now)
# Where the generation's placement jams (a measurement behind the scene's jamming refusal,
# docs/scenes.md); built, not run by ctest.
add_executable(pendular_generation_jamming generation_jamming.cpp)
target_link_libraries(pendular_generation_jamming PRIVATE pendular_solver)
