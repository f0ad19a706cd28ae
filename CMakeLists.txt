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
# GCC notes, once per file, that 32-byte vectors (the engine's padded rows,
# engine/lane_transpose.hpp) were passed by value differently before GCC 4.6 when AVX is
# off: nothing here passes them across a library boundary.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-psabi)
endif()
# Neither flag changes a computed value: sqrt need not set errno, and floating-point
# operations are taken not to trap (IEEE non-stop arithmetic, which the code assumes
# anyway). Both are needed for the pair kernel's jump-free loop (engine/pair_lanes.hpp) to
# become SIMD code: a quotient or square root formed on every lane then selected.
add_compile_options(-fno-math-errno -fno-trapping-math)
# No contraction of a·b + c into one fused multiply-add: every operation is rounded as
# written, so the instruction set does not change results (checked: the x86-64 baseline
# and AVX2 builds write identical dry and wet run series), and results can be compared
# across machines. Costs nothing measurable in the step.
add_compile_options(-ffp-contract=off)
# Instruction set: the machine that builds (the pair kernel runs 4 lanes with AVX2 against
# 2 with the x86-64 baseline). For a cluster whose compute nodes differ from the build
# host, configure with -DPENDULAR_ARCH=<the nodes' -march, e.g. znver3 or x86-64-v3>;
# an empty value keeps the compiler's default (x86-64 baseline).
set(PENDULAR_ARCH "native" CACHE STRING "-march value for the build (empty: compiler default)")
if(PENDULAR_ARCH)
  add_compile_options(-march=${PENDULAR_ARCH})
endif()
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
