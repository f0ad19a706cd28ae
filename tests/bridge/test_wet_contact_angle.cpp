// A wet DEM run at the edge of the contact angles the scene accepts (the bridge table's range)
// gives a physical degree of saturation, and an angle beyond it is refused before any work.
// Before the table knew its domain, θ = 89.9° ran with placeholder menisci (V* = 1, i.e. one
// R2³ of liquid per meniscus) and reported Sr = 95% for this packing, with exit status 0.
#include "app/run_command.hpp"
#include "bridge/case.hpp"
#include "runfile/run_reader.hpp"
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <unistd.h>

using namespace pendular;
namespace fs = std::filesystem;

namespace {

fs::path temp(const std::string& what) {
  return fs::temp_directory_path() / ("pendular-theta-" + std::to_string(::getpid()) + "-" + what);
}

// 200 spheres, compacted, then wetted at 30 kPa (u* = Δu·R2/γ from 7 to 14): seconds.
int run_wet(const std::string& theta_deg, const fs::path& out) {
  const fs::path scene = temp("scene.toml");
  std::ofstream(scene) << "stages = [\"generate\", \"compact\", \"friction\", \"wet\"]\n"
                          "[particles]\ncount = 200\nseed = 3\n[compaction]\nstrain_rate = 400\n"
                          "[capillary]\nsuction = 30e3\n"
                          "[output]\nvtk = false\nseries_interval = 100\n";
  fs::remove_all(out);
  app::RunOptions o;
  o.scene_path = scene.string();
  o.out_dir = out.string();
  o.overrides = {"capillary.contact_angle_deg=" + theta_deg};
  o.quiet = true;
  const int code = app::run_scene(o);
  fs::remove(scene);
  return code;
}

// At θ = 89° a meniscus has δ1 + δ2 < 180° − 2θ = 2°: its liquid lies within ρ = R2·sin 2°
// of the axis, where the gap between the spheres is below ρ²/R1 + Un_rup <= 2ρ²/R2 + 1e-4·R2
// (R1 >= R2/2 here; S*_rup < 1e-4 for r in [1, 2], u* in [6, 30] by `pendular-solve bridge
// --rupture`), so V < πρ²·(2ρ²/R2 + 1e-4·R2) ≈ 1e-5·R2³ <= 1e-5·R_max³. With the pores
// n/(1 − n)·ΣVgrain >= n/(1 − n)·N·(4π/3)·R_min³ this bounds Sr from the run's own menisci
// count and porosity, independently of the bridge model; placeholder menisci (V = R2³) break
// it by five decades. Sr > 0: menisci form at contact. (θ = 0° gives Sr ≈ 1.1% here.)
TEST(WetContactAngle, EdgeOfTheRangeGivesAPhysicalSaturation) {
  const fs::path out = temp("edge");
  char theta[32];
  std::snprintf(theta, sizeof theta, "%g", bridge::max_table_contact_angle_deg);
  ASSERT_EQ(run_wet(theta, out), 0);
  runfile::RunReader r((out / "run.h5").string());
  const double sr = r.series("saturation").back(), menisci = r.series("menisci").back();
  const double n = r.series("porosity").back();
  constexpr double r_min = 1.75e-5, r_max = 3.5e-5, pi = 3.14159265358979323846;
  const double rho = std::sin(2.0 * pi / 180.0); // /R2
  const double v_max = pi * rho * rho * (2.0 * rho * rho + 1e-4) * r_max * r_max * r_max;
  const double pores = n / (1.0 - n) * 200.0 * 4.0 / 3.0 * pi * r_min * r_min * r_min;
  EXPECT_GT(menisci, 0.0);
  EXPECT_GT(sr, 0.0);
  EXPECT_LT(sr, 100.0 * menisci * v_max / pores) << "menisci " << menisci << ", n " << n;
  fs::remove_all(out);
}

// Beyond the range: exit 2 (invalid input, nothing started), no run file.
TEST(WetContactAngle, BeyondTheRangeIsRefusedBeforeWork) {
  const fs::path out = temp("beyond");
  EXPECT_EQ(run_wet("89.9", out), 2);
  EXPECT_FALSE(fs::exists(out / "run.h5"));
  fs::remove_all(out);
}

} // namespace
