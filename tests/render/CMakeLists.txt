# Tests of the headless renderer (render/). Fast: each test renders small images.

# Writes tiny run.h5 files with the HDF5 C API (no dependency on the solver, nor on the
# run-file library the reader under test is built on).
if(NOT TARGET hdf5::hdf5)
  find_package(HDF5 REQUIRED COMPONENTS C)
endif()
add_library(pendular_render_fixture STATIC runfile_fixture.cpp)
target_include_directories(pendular_render_fixture PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pendular_render_fixture PUBLIC hdf5::hdf5)

# A 10,000-sphere wet snapshot for docs/performance-render.md (not run as a test).
add_executable(make-synthetic-run make_synthetic_run.cpp)
target_link_libraries(make-synthetic-run PRIVATE pendular_render_fixture)

add_executable(test_render
  test_headless_window.cpp
  test_runfile_reader.cpp
  test_csv_and_labels.cpp
  test_network_image.cpp
  test_chart.cpp
  test_cli.cpp
  test_curves_stage.cpp
  png_probe.cpp
  test_environment.cpp
)
# The network picture's colour bar against the colour map (scripts/mutate.sh).
target_sources(test_render PRIVATE test_colour_bar.cpp)
target_link_libraries(test_render PRIVATE pendular_render pendular_render_fixture GTest::gtest_main)
# The CLI tests run the real executable.
add_dependencies(test_render pendular-render)
target_compile_definitions(test_render PRIVATE
  PENDULAR_RENDER_EXE="$<TARGET_FILE:pendular-render>")
gtest_discover_tests(test_render DISCOVERY_TIMEOUT 60)
