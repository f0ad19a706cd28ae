cmake_minimum_required(VERSION 3.25)
project(pendular VERSION 0.1.0 LANGUAGES C CXX)

# Release unless told otherwise: this is a simulation code, a Debug default would mislead
# every timing a user takes.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PENDULAR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PENDULAR_BUILD_BENCH "Build Google Benchmark kernels" ON)
option(PENDULAR_BUILD_RENDER "Build the headless renderer (VTK rendering, OSMesa)" ON)
option(PENDULAR_BUILD_BRIDGE "Build the liquid-bridge library and its CLI" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(PENDULAR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(CLI11 REQUIRED)

# Code version recorded in every run file: regenerated at every build (cmake/version.cmake).
set(PENDULAR_VERSION_HEADER ${CMAKE_BINARY_DIR}/generated/pendular_version.hpp)
add_custom_target(pendular_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${PENDULAR_VERSION_HEADER}
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${PENDULAR_VERSION_HEADER}
  COMMENT "Code version for run files")

enable_testing()

add_subdirectory(solver)
if(EXISTS ${CMAKE_SOURCE_DIR}/postproc/CMakeLists.txt)
  add_subdirectory(postproc)
endif()
if(PENDULAR_BUILD_RENDER AND EXISTS ${CMAKE_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
add_subdirectory(tests)
if(PENDULAR_BUILD_BENCH AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
