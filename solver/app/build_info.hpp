#pragma once
// What a build is: the code version (project version and `git describe` at build time), the
// build type and the instruction set. Printed by every executable's --version and recorded
// in run files; only build_info.cpp reads the generated version header, so a new commit
// recompiles that one file.
#include <string>

namespace pendular {

/// PROJECT_VERSION-<git describe --always --dirty --tags>, e.g. "0.1.0-2584821".
const char* code_version();

/// The one --version line of `program`: its code version, the build type and the
/// instruction set (-march and whether the AVX2 pair gather is compiled in), e.g.
/// "pendular-solve 0.1.0-2584821 (Release, -march=native, AVX2)".
std::string version_line(const std::string& program);

} // namespace pendular
