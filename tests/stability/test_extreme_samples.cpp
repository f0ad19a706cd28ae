// Extreme samples run the whole loading program to the end: the largest size
// ratio the scene accepts (radius_max = 10·radius_min) and a tiny sample (N = 50), each
// through generate → compact → friction → triaxial at fast rates and a small axial strain.
// Expectations: exit 0, status "completed", every recorded series value finite, porosity
// in (0, 1), and at the end of the friction stage (which ends only when the servo holds
// σ within equilibrium.stress_tolerance = 1% of the 10 kPa confinement) the last recorded
// stresses within 5% of it: the last series row may precede the stage end by up to
// series_interval steps, during which the servo still corrects (a systematic miss of
// tens of percent, e.g. walls losing the sample, is what this catches).
#include "app/run_command.hpp"
#include "runfile/run_reader.hpp"
#include <chrono>
#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <unistd.h>

using namespace pendular;

namespace {
constexpr double kConfinement = 10e3;

void run_to_end(const std::string& name, std::vector<std::string> overrides) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("pendular-stability-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  app::RunOptions o;
  o.scene_path = std::string(PENDULAR_SOURCE_DIR) + "/tests/regression/small-triaxial.toml";
  o.out_dir = dir.string();
  overrides.push_back("loading.max_axial_strain=0.02");
  overrides.push_back("output.series_interval=50");
  o.overrides = overrides;
  o.quiet = true;
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(app::run_scene(o), 0);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  runfile::RunReader r((dir / "run.h5").string());
  EXPECT_EQ(r.status(), "completed");
  for (const std::string& c : r.series_columns())
    for (double x : r.series(c)) ASSERT_TRUE(std::isfinite(x)) << "column " << c;
  const auto stage = r.series("stage"), porosity = r.series("porosity");
  const auto s1 = r.series("sigma1"), s2 = r.series("sigma2"), s3 = r.series("sigma3");
  const auto eps1 = r.series("eps1");
  ASSERT_FALSE(stage.empty());
  long last_friction = -1;
  for (std::size_t i = 0; i < stage.size(); ++i)
    if (stage[i] == 2) last_friction = long(i);
  ASSERT_GE(last_friction, 0) << "no series row in the friction stage";
  const std::size_t f = std::size_t(last_friction);
  EXPECT_GT(porosity[f], 0.0);
  EXPECT_LT(porosity[f], 1.0);
  EXPECT_GT(porosity.back(), 0.0);
  EXPECT_LT(porosity.back(), 1.0);
  for (double s : {s1[f], s2[f], s3[f]}) EXPECT_NEAR(s / kConfinement, 1.0, 0.05) << name;
  // The triaxial stage reached its strain, and the sample resists it (q > 0 on average
  // over the last rows is too noisy on 50 spheres; σ1 > 0 is the weak, sure statement).
  EXPECT_EQ(stage.back(), 3);
  EXPECT_GT(s1.back(), 0.0);
  std::printf("%s: %.1f s wall, porosity after friction %.4f, sigma/conf %.4f %.4f %.4f, "
              "end eps1 %.4f\n",
              name.c_str(), wall, porosity[f], s1[f] / kConfinement, s2[f] / kConfinement,
              s3[f] / kConfinement, eps1.back());
  std::filesystem::remove_all(dir);
}
} // namespace

TEST(ExtremeSamples, SizeRatioTenRunsToTheEnd) {
  run_to_end("ratio10",
             {"particles.count=200", "particles.radius_min=1e-5", "particles.radius_max=1e-4"});
}

TEST(ExtremeSamples, FiftySpheresRunToTheEnd) {
  run_to_end("n50", {"particles.count=50"});
}
