#pragma once
// Real run files for the post-processing tests: the solver (PENDULAR_SOLVE) runs a dry and
// a wet triaxial on 80 spheres at fast rates (a few seconds each) once per test process;
// tests read them or damaged copies of them.
#include "runfile/run_reader.hpp"
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace pendular::test {
namespace fs = std::filesystem;

inline const char* kScene = R"(stages = ["generate", "compact", "friction", "triaxial"]
[particles]
count = 80
seed = 3
radius_min = 1.75e-5
radius_max = 3.5e-5
density = 2600
[material]
young_modulus = 50e6
stiffness_ratio = 0.5
friction_deg = 30
compaction_friction_deg = 1
[compaction]
stress = 10e3
strain_rate = 400
[loading]
confinement = 10e3
strain_rate = 400
max_axial_strain = 0.15
[output]
series_interval = 50
snapshot_strain_interval = 0
vtk = false
)";

struct Result {
  int status = -1;
  std::string output; // stdout and stderr
};

inline Result shell(const std::string& command) {
  const fs::path log =
      fs::temp_directory_path() / ("pendular-post-cmd-" + std::to_string(getpid()));
  Result r;
  const int raw = std::system((command + " > '" + log.string() + "' 2>&1").c_str());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::ifstream in(log);
  std::stringstream s;
  s << in.rdbuf();
  r.output = s.str();
  fs::remove(log);
  return r;
}

// Paths here have no quote in them (temp_directory_path and fixed names).
inline std::string sh_quote(const fs::path& p) {
  std::string s = "'"; // appended, not "'" + ...: GCC 12 warns falsely (-Wrestrict) on that
  s += p.string();
  s += '\'';
  return s;
}

class RealRuns : public ::testing::Test {
public:
  static inline fs::path dir; // the runs and their damaged copies

protected:
  static void SetUpTestSuite() {
    dir = fs::temp_directory_path() / ("pendular-post-runs-" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "dry.toml") << kScene;
    std::string wet = kScene;
    wet.replace(wet.find("\"friction\", \"triaxial\""), 22, "\"friction\", \"wet\", \"triaxial\"");
    std::ofstream(dir / "wet.toml") << wet << "[capillary]\nsuction = 20e3\nbranch = \"drying\"\n";
    for (const char* name : {"dry", "wet"}) {
      const Result r = shell(std::string("OMP_NUM_THREADS=1 ") + PENDULAR_SOLVE + " run " +
                             sh_quote(dir / (std::string(name) + ".toml")) + " --out " +
                             sh_quote(dir / name) + " --quiet");
      ASSERT_EQ(r.status, 0) << r.output;
    }
  }
  static void TearDownTestSuite() { fs::remove_all(dir); }
  static std::string run(const char* name) { return (dir / name / "run.h5").string(); }

  // The raw triaxial rows of `column`, read without the post-processing library.
  static std::vector<double> triaxial(const std::string& path, const std::string& column) {
    const runfile::RunReader r(path);
    int index = -1;
    for (const std::string& s : r.stages())
      if (s.substr(3) == "triaxial") index = std::stoi(s.substr(0, 2));
    const std::vector<double> stage = r.series("stage"), all = r.series(column);
    std::vector<double> out;
    for (std::size_t i = 0; i < all.size(); ++i)
      if (stage[i] == index) out.push_back(all[i]);
    return out;
  }
};

// A copy of `source` as DIR/NAME/run.h5, to be damaged by a test.
inline fs::path damaged_copy(const fs::path& dir, const std::string& source,
                             const std::string& name) {
  const fs::path d = dir / name;
  fs::create_directories(d);
  fs::copy_file(source, d / "run.h5", fs::copy_options::overwrite_existing);
  return d / "run.h5";
}

} // namespace pendular::test
