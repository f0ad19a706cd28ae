# Liquid-bridge numerics (Young-Laplace solver, tables, closed forms): pure numerics.
if(PENDULAR_BUILD_BRIDGE AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bridge/CMakeLists.txt)
  add_subdirectory(bridge)
endif()

find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)

# What the build is (code version, build type, instruction set): every executable's
# --version and the run files' code_version. Only build_info.cpp reads the version header,
# regenerated at every build, so a new commit recompiles that file alone.
add_library(pendular_build_info STATIC app/build_info.cpp)
target_include_directories(pendular_build_info PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(pendular_build_info PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_compile_definitions(pendular_build_info PRIVATE PENDULAR_BUILD_TYPE="$<CONFIG>"
                                                       PENDULAR_MARCH="${PENDULAR_ARCH}")
add_dependencies(pendular_build_info pendular_version)
set_source_files_properties(app/build_info.cpp PROPERTIES OBJECT_DEPENDS ${PENDULAR_VERSION_HEADER})

# The run-file format: schema, writer and reader. Knows nothing of the engine; the
# post-processor and the renderer link only this.
add_library(pendular_runfile STATIC
  runfile/h5file.cpp
  runfile/run_writer.cpp
  runfile/run_reader.cpp)
target_include_directories(pendular_runfile PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${HDF5_C_INCLUDE_DIRS})
target_link_libraries(pendular_runfile PUBLIC ${HDF5_C_LIBRARIES})
target_compile_definitions(pendular_runfile PUBLIC ${HDF5_C_DEFINITIONS})

add_library(pendular_solver STATIC
  engine/particles.cpp
  engine/contact_store.cpp
  engine/neighbour_grid.cpp
  engine/simulation.cpp
  engine/timestep.cpp
  engine/capillary_state.cpp
  physics/menisci_fusion.cpp
  loading/stage_driver.cpp
  loading/generation.cpp
  loading/equilibrium.cpp
  loading/triaxial.cpp
  loading/wetting.cpp
  loading/initial_overlap.cpp
  loading/physical_checks.cpp
  io/scene.cpp
  io/state_file.cpp
  io/vtk_writer.cpp
  io/run_recorder.cpp
  io/progress.cpp
  app/run_folder.cpp
  app/run_command.cpp)
target_include_directories(pendular_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pendular_solver PUBLIC pendular_build_info pendular_runfile pendular_bridge Eigen3::Eigen OpenMP::OpenMP_CXX CLI11::CLI11
                      VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
vtk_module_autoinit(TARGETS pendular_solver MODULES VTK::CommonCore VTK::CommonDataModel VTK::IOXML)

# The command line as a library: pendular-solve is its main(), and tests/fuzz drives it
# in-process (forked) without the executable's start-up.
add_library(pendular_cli STATIC app/cli.cpp)
target_link_libraries(pendular_cli PUBLIC pendular_solver)
if(TARGET pendular_bridge_command)
  target_link_libraries(pendular_cli PUBLIC pendular_bridge_command)
  target_compile_definitions(pendular_cli PRIVATE PENDULAR_HAVE_BRIDGE_COMMAND)
endif()

add_executable(pendular-solve app/main.cpp)
target_link_libraries(pendular-solve PRIVATE pendular_cli)
