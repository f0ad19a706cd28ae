#include "app/build_info.hpp"
#include "pendular_version.hpp" // generated at every build: PENDULAR_VERSION

// Set by solver/CMakeLists.txt for this file alone: the configuration and the -march value
// (PENDULAR_ARCH, empty for the compiler's default). This file is compiled with the same
// flags as the engine, so __AVX2__ here says whether the engine's pair gather
// (engine/pair_gather.hpp) is the AVX2 one or the one-candidate-at-a-time fallback.
#ifndef PENDULAR_BUILD_TYPE
#define PENDULAR_BUILD_TYPE ""
#endif
#ifndef PENDULAR_MARCH
#define PENDULAR_MARCH ""
#endif

namespace pendular {

const char* code_version() {
  return PENDULAR_VERSION;
}

std::string version_line(const std::string& program) {
  const std::string build_type = PENDULAR_BUILD_TYPE;
  const std::string march = PENDULAR_MARCH;
#if defined(__AVX2__)
  const char* simd = "AVX2";
#else
  const char* simd = "no AVX2";
#endif
  return program + " " + code_version() + " (" +
         (build_type.empty() ? "no build type" : build_type) + ", " +
         (march.empty() ? "default -march" : "-march=" + march) + ", " + simd + ")";
}

} // namespace pendular
