# Liquid-bridge tests (solver/bridge). GTest and GoogleTest come from tests/CMakeLists.txt.
add_executable(pendular_bridge_tests
  test_young_laplace.cpp
  test_queries.cpp
  test_closed_forms.cpp
  test_table.cpp
  test_table_domain.cpp
  test_capillary_table.cpp
  test_hard_cases.cpp
  test_table_h5.cpp
  test_yade_tables.cpp
  test_command.cpp
)
target_link_libraries(pendular_bridge_tests PRIVATE pendular_bridge pendular_bridge_h5
                      pendular_bridge_command GTest::gtest_main)
# The thread-count independence tests set the number of OpenMP threads.
if(NOT OpenMP_CXX_FOUND)
  find_package(OpenMP COMPONENTS CXX)
endif()
if(OpenMP_CXX_FOUND)
  target_link_libraries(pendular_bridge_tests PRIVATE OpenMP::OpenMP_CXX)
endif()

# A minimal `pendular-solve`-like driver so the CLI is tested as a process (exit codes,
# stdout/stderr), independently of the lead's main.
add_executable(pendular_bridge_cli_driver cli_driver.cpp)
target_link_libraries(pendular_bridge_cli_driver PRIVATE pendular_bridge_command)
target_compile_definitions(pendular_bridge_tests PRIVATE
  PENDULAR_BRIDGE_CLI_DRIVER="$<TARGET_FILE:pendular_bridge_cli_driver>")
add_dependencies(pendular_bridge_tests pendular_bridge_cli_driver)

# test_table_h5 calls the HDF5 C API directly to corrupt a file on purpose.
if(TARGET hdf5::hdf5)
  target_link_libraries(pendular_bridge_tests PRIVATE hdf5::hdf5)
else()
  target_include_directories(pendular_bridge_tests SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
  target_link_libraries(pendular_bridge_tests PRIVATE ${HDF5_C_LIBRARIES})
endif()

gtest_discover_tests(pendular_bridge_tests PROPERTIES LABELS bridge DISCOVERY_TIMEOUT 60)

# The capillary law's contact-angle range seen from a wet DEM run (needs the whole solver).
if(TARGET pendular_solver)
  add_executable(pendular_bridge_dem_tests test_wet_contact_angle.cpp)
  target_link_libraries(pendular_bridge_dem_tests PRIVATE pendular_solver GTest::gtest_main)
  gtest_discover_tests(pendular_bridge_dem_tests PROPERTIES LABELS bridge DISCOVERY_TIMEOUT 60
                       ENVIRONMENT "${PENDULAR_TEST_ENV}")
endif()
